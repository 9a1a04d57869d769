// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ProblemFamily.h"

#include "ompl_portfolio/core/Error.h"
#include "../core/JsonNesting.h"
#include "ompl_portfolio/problems/ArmFamily.h"
#include "ompl_portfolio/problems/ArmGenerator.h"
#include "ompl_portfolio/problems/Nav2dFamily.h"
#include "ompl_portfolio/problems/Nav2dGenerator.h"
#include "ompl_portfolio/problems/RigidBodyFamily.h"
#include "ompl_portfolio/problems/RigidBodyProblem.h"

#include <nlohmann/json.hpp>

#include <mutex>

namespace ompl_portfolio
{
    std::optional<RigidBodyProblem> Problem::exportMeshes(const std::string &) const
    {
        return std::nullopt;
    }

    Registry<ProblemFamily> &problemFamilies()
    {
        static Registry<ProblemFamily> registry("problem family");
        static std::once_flag builtIns;
        std::call_once(
            builtIns,
            []
            {
                registry.add(
                    "nav2d",
                    ProblemFamily{[](const std::string &line)
                                  { return makeNav2dFamilyProblem(problemFromJsonLine(line)); },
                                  [generator = Nav2dGenerator()](std::uint64_t seed, std::uint64_t index)
                                  { return makeNav2dFamilyProblem(generator.generate(seed, index)); },
                                  {}});
                registry.add(RigidBodyFamilyProblem::kFamily,
                             ProblemFamily{[](const std::string &line) -> ProblemPtr
                                           { return RigidBodyFamilyProblem::fromJsonLine(line); },
                                           [generator = RigidBodyBoxGenerator()](
                                               std::uint64_t seed, std::uint64_t index) -> ProblemPtr {
                                               return std::make_shared<RigidBodyFamilyProblem>(
                                                   generator.generate(seed, index));
                                           },
                                           {}});
                auto armGenerator = [](const ArmGenerator &generator)
                {
                    return [generator](std::uint64_t seed, std::uint64_t index) -> ProblemPtr
                    { return std::make_shared<ArmFamilyProblem>(generator.generate(seed, index)); };
                };
                registry.add(
                    ArmFamilyProblem::kFamily,
                    ProblemFamily{[](const std::string &line) -> ProblemPtr
                                  { return ArmFamilyProblem::fromJsonLine(line); },
                                  armGenerator(ArmGenerator()),
                                  [armGenerator](const std::vector<std::pair<std::string, std::string>> &options)
                                  { return armGenerator(ArmGenerator(ArmGeneratorParameters::fromOptions(options))); }});
            });
        return registry;
    }

    ProblemPtr problemFromLine(const std::string &line)
    {
        requireJsonNesting(line);
        nlohmann::json j;
        try
        {
            j = nlohmann::json::parse(line);
        }
        catch (const nlohmann::json::exception &e) // parse errors, and numbers beyond a double's range
        {
            throw Error(std::string("not valid JSON (") + e.what() + ")");
        }
        if (!j.is_object())
            throw Error("a problem line must be a JSON object");
        if (!j.contains("family"))
            throw Error("missing field 'family'");
        if (!j["family"].is_string())
            throw Error("field 'family' must be a string");
        return problemFamilies().get(j["family"].get<std::string>()).read(line);
    }
} // namespace ompl_portfolio
