// SPDX-License-Identifier: BSD-3-Clause
// Example plugin: makes more of OMPL's geometric planners available by name, for portfolios,
// labelling and benchmark configurations (`--plugin build/lib/libompl_portfolio_extra_planners.so`).
#include <ompl_portfolio/core/Plugin.h>
#include <ompl_portfolio/planning/PlannerRegistry.h>

#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>

namespace
{
    template <typename P> void add(const std::string &name)
    {
        ompl_portfolio::planners().add(name,
                                       [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                       { return std::make_shared<P>(si); });
    }
} // namespace

OMPL_PORTFOLIO_PLUGIN
{
    add<ompl::geometric::PDST>("PDST");
    add<ompl::geometric::ProjEST>("ProjEST");
    add<ompl::geometric::LBTRRT>("LBTRRT");
    add<ompl::geometric::SPARS>("SPARS");
}
