// SPDX-License-Identifier: BSD-3-Clause
#include "Commands.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/robot/DisabledCollisionSampling.h"

#include <cstdio>

namespace ompl_portfolio::cli
{
    void addSrdfPairsCommand(CLI::App &app)
    {
        struct Options
        {
            std::string urdf;
            std::vector<std::string> packageRoots;
            std::size_t samples{100000};
            std::uint64_t seed{1};
        };
        auto o = std::make_shared<Options>();
        CLI::App *cmd = app.add_subcommand(
            "srdf-pairs", "Print the <disable_collisions> elements of an SRDF for a URDF robot, found as MoveIt's "
                          "setup assistant finds them (adjacent, colliding by default, always or never in random "
                          "configurations)");
        cmd->add_option("--urdf", o->urdf, "Robot description (.urdf)")->required();
        cmd->add_option("--package-root", o->packageRoots, "Where package:// mesh URIs are looked up (repeatable)");
        cmd->add_option("--samples", o->samples, "Random configurations to sample")->capture_default_str();
        cmd->add_option("--seed", o->seed, "Seed of the configurations (SplitMix64)")->capture_default_str();
        cmd->callback(
            [o]
            {
                if (o->samples == 0)
                    throw Error("--samples must be positive");
                const auto model = robot::RobotModel::fromUrdfFile(o->urdf, o->packageRoots);
                const auto pairs = robot::sampleDisabledCollisions(model, o->samples, o->seed);
                std::printf("  <!-- %zu pairs: ompl_portfolio srdf-pairs --samples %zu --seed %llu -->\n%s",
                            pairs.size(), o->samples, static_cast<unsigned long long>(o->seed),
                            robot::disabledCollisionsXml(pairs).c_str());
            });
    }
} // namespace ompl_portfolio::cli
