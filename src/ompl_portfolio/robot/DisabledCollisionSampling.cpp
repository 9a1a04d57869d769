// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/DisabledCollisionSampling.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/SplitMix64.h"
#include "ompl_portfolio/robot/RobotCollisionChecker.h"

#include <cmath>
#include <map>
#include <set>

namespace ompl_portfolio::robot
{
    std::vector<DisabledCollision> sampleDisabledCollisions(const RobotModel &model, std::size_t samples,
                                                            std::uint64_t seed)
    {
        if (samples == 0)
            throw Error(model.source() + ": sampleDisabledCollisions: needs at least one sample");
        const RobotCollisionChecker checker(model, {}, {});
        const auto &links = model.links();
        const auto name = [&](int link) { return links[static_cast<std::size_t>(link)].name; };

        std::vector<DisabledCollision> adjacent, inDefault, always, never;
        for (int a = 0; a < static_cast<int>(links.size()); ++a)
            for (int b = a + 1; b < static_cast<int>(links.size()); ++b)
                if (!links[a].shapes.empty() && !links[b].shapes.empty() && checker.adjacent(a, b))
                    adjacent.push_back({name(a), name(b), "Adjacent"});

        const std::vector<std::pair<int, int>> tested = checker.selfCheckedLinkPairs();
        const auto defaultPairs = checker.collidingLinkPairs(model.defaultConfiguration());
        const std::set<std::pair<int, int>> collideByDefault(defaultPairs.begin(), defaultPairs.end());
        std::map<std::pair<int, int>, std::size_t> hits;
        SplitMix64 rng(seed);
        std::vector<double> q(model.joints().size(), 0.0);
        for (std::size_t i = 0; i < samples; ++i)
        {
            for (std::size_t j = 0; j < q.size(); ++j)
            {
                const Joint &joint = model.joints()[j];
                if (!joint.movable())
                    continue;
                const bool continuous = joint.type == Joint::Type::Continuous;
                const double lo = continuous ? -M_PI : joint.lower, hi = continuous ? M_PI : joint.upper;
                q[j] = lo + (hi - lo) * rng.unit();
            }
            for (const auto &pair : checker.collidingLinkPairs(q))
                ++hits[pair];
        }
        for (const auto &pair : tested)
        {
            const std::size_t count = hits.count(pair) ? hits.at(pair) : 0;
            if (collideByDefault.count(pair))
                inDefault.push_back({name(pair.first), name(pair.second), "Default"});
            else if (count == samples)
                always.push_back({name(pair.first), name(pair.second), "Always"});
            else if (count == 0)
                never.push_back({name(pair.first), name(pair.second), "Never"});
        }
        std::vector<DisabledCollision> all = adjacent;
        for (const auto *group : {&inDefault, &always, &never})
            all.insert(all.end(), group->begin(), group->end());
        return all;
    }

    std::string disabledCollisionsXml(const std::vector<DisabledCollision> &pairs)
    {
        std::string xml;
        for (const auto &p : pairs)
            xml += "  <disable_collisions link1=\"" + p.link1 + "\" link2=\"" + p.link2 + "\" reason=\"" + p.reason +
                   "\"/>\n";
        return xml;
    }
} // namespace ompl_portfolio::robot
