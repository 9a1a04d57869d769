// SPDX-License-Identifier: BSD-3-Clause
// Example plugin: makes more of OMPL's (asymptotically optimal) geometric planners available by name, for
// portfolios, labelling and benchmark configurations (`--plugin
// build/lib/libompl_portfolio_extra_planners.so`).
#include <ompl_portfolio/core/Plugin.h>
#include <ompl_portfolio/planning/PlannerRegistry.h>

#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/sst/SST.h>

namespace
{
    template <typename P> void add(const std::string &name)
    {
        ompl_portfolio::plannerFactories().add(name,
                                       [](const ompl::base::SpaceInformationPtr &si) -> ompl::base::PlannerPtr
                                       { return std::make_shared<P>(si); });
    }
} // namespace

OMPL_PORTFOLIO_PLUGIN
{
    add<ompl::geometric::BITstar>("BITstar");
    add<ompl::geometric::InformedRRTstar>("InformedRRTstar");
    add<ompl::geometric::RRTsharp>("RRTsharp");
    add<ompl::geometric::SST>("SST");
}
