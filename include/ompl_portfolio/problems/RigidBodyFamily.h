// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Problem.h"
#include "ompl_portfolio/problems/RigidBodyProblem.h"

#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A box of a generated rigid-body scene: centre, orientation and full side lengths.
    struct RigidBodyBox
    {
        Eigen::Vector3d center{Eigen::Vector3d::Zero()};
        Eigen::Quaterniond orientation{Eigen::Quaterniond::Identity()};
        Eigen::Vector3d size{Eigen::Vector3d::Ones()};
    };

    /// Family "rigid-body": a rigid robot among static obstacles in SE(2) or SE(3), as in
    /// OMPL.app. Robot and world are mesh files (a RigidBodyProblem) or, for generated scenes,
    /// boxes written into the problem line itself; collision checking is FCL's in both cases.
    class RigidBodyFamilyProblem final : public Problem
    {
    public:
        /// `robotBox` / `worldBoxes` replace `problem.robotMesh` / `problem.worldMesh` when set /
        /// non-empty. Throws Error for an empty id or a robot or world that is neither.
        RigidBodyFamilyProblem(std::string id, RigidBodyProblem problem,
                               std::optional<Eigen::Vector3d> robotBox = std::nullopt,
                               std::vector<RigidBodyBox> worldBoxes = {}, std::string generatorJson = "{}");

        static constexpr const char *kFamily = "rigid-body";

        const std::string &id() const override { return id_; }
        const std::string &family() const override { return family_; }
        Scene scene() const override;
        PlanningContext planningContext() const override;
        SceneProviderPtr sceneProvider() const override;
        std::string toJsonLine() const override;

        const RigidBodyProblem &rigidBody() const { return problem_; }
        const std::optional<Eigen::Vector3d> &robotBox() const { return robotBox_; }
        const std::vector<RigidBodyBox> &worldBoxes() const { return worldBoxes_; }

        /// Parses a problem line of this family; throws Error naming the field.
        static std::shared_ptr<const RigidBodyFamilyProblem> fromJsonLine(const std::string &line);

    private:
        std::string id_;
        std::string family_{kFamily};
        RigidBodyProblem problem_;
        std::optional<Eigen::Vector3d> robotBox_;
        std::vector<RigidBodyBox> worldBoxes_;
        std::string generatorJson_;
    };

    /// Parameters of the small generated SE(3) family: a box robot among randomly placed and
    /// oriented boxes in the unit cube, start on the low-x side, goal on the high-x side.
    struct RigidBodyBoxParameters
    {
        double workspace{1.0};                       ///< the robot frame's origin in [0, workspace]^3
        Eigen::Vector3d robotSize{0.16, 0.06, 0.06}; ///< the robot box's side lengths
        int minObstacles{3};
        int maxObstacles{7};
        double obstacleSizeMin{0.08};
        double obstacleSizeMax{0.35};
        double endMargin{0.12};    ///< start x and goal x this far inside the cube
        int placementAttempts{50}; ///< draws of a collision-free start / goal
    };

    /// Deterministic generator of SE(3) box scenes: problem `index` of seed `seed` is always the
    /// same bytes, independent of how many are generated. Start and goal are drawn until the robot
    /// touches no box (up to placementAttempts, then the last draw is kept: such a problem labels
    /// as an invalid start or goal).
    class RigidBodyBoxGenerator
    {
    public:
        explicit RigidBodyBoxGenerator(RigidBodyBoxParameters parameters = {});
        RigidBodyFamilyProblem generate(std::uint64_t seed, std::uint64_t index) const;

    private:
        RigidBodyBoxParameters parameters_;
    };
} // namespace ompl_portfolio
