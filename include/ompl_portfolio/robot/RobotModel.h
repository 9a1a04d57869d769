// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/scene/TriangleMesh.h"

#include <Eigen/Geometry>

#include <memory>
#include <string>
#include <vector>

namespace ompl_portfolio::robot
{
    /// A collision shape of a link (in the link frame) or of a scene (in the scene frame).
    struct CollisionShape
    {
        enum class Kind
        {
            Box,      ///< `size` = full extents x, y, z
            Cylinder, ///< `size` = (radius, length, 0), axis along local z, centred
            Sphere,   ///< `size` = (radius, 0, 0)
            Mesh      ///< the triangles of `mesh`, each vertex scaled by `size` (x, y, z factors)
        };
        Kind kind = Kind::Box;
        Eigen::Vector3d size = Eigen::Vector3d::Zero();
        Eigen::Isometry3d origin = Eigen::Isometry3d::Identity(); ///< shape frame in the link frame
        /// Mesh only: the unscaled triangles, shared by every shape (and copy of a model) that uses
        /// the same file, never modified.
        std::shared_ptr<const TriangleMesh> mesh;
    };

    /// A rigid body of the robot.
    struct Link
    {
        std::string name;
        int parentJoint = -1; ///< index into RobotModel::joints(), -1 for the root link
        std::vector<CollisionShape> shapes;
    };

    /// A joint between two links. Values are radians (revolute, continuous) or metres (prismatic).
    struct Joint
    {
        enum class Type
        {
            Fixed,
            Revolute,
            Continuous,
            Prismatic
        };
        std::string name;
        Type type = Type::Fixed;
        int parentLink = -1;
        int childLink = -1;
        Eigen::Isometry3d origin =
            Eigen::Isometry3d::Identity();               ///< child frame at value 0, in the parent frame
        Eigen::Vector3d axis = Eigen::Vector3d::UnitX(); ///< unit axis in the child frame
        double lower = 0.0;                              ///< limits; continuous joints have none (-inf, inf)
        double upper = 0.0;

        /// True for revolute, continuous and prismatic joints.
        bool movable() const { return type != Type::Fixed; }
    };

    /// A kinematic tree read from a URDF file (urdfdom): links with box / cylinder / sphere / mesh
    /// collision geometry, joints with origins, axes and limits, and forward kinematics in Eigen.
    ///
    /// Joints are stored in topological order (a joint's parent link is the root or the child of an
    /// earlier joint), so forward kinematics is one pass. A configuration of the whole model is one
    /// value per joint (`joints().size()` values, fixed joints' entries ignored).
    class RobotModel
    {
    public:
        /// Reads a URDF file. Throws ompl_portfolio::Error naming the file and the element on a
        /// missing or malformed file, and on a mesh that cannot be found or read.
        ///
        /// `<mesh filename= scale=>` is read through scene/MeshLoader (Assimp: STL, OBJ, COLLADA,
        /// ...). A relative filename is relative to the URDF's folder, `file://` is stripped, and
        /// `package://PKG/REST` is looked up as ROOT/PKG/REST (or ROOT/REST when ROOT's own folder
        /// name is PKG) in `packageRoots`, then in the roots of the environment variable
        /// kPackagePathVariable (colon-separated, like ROS_PACKAGE_PATH).
        static RobotModel fromUrdfFile(const std::string &path, const std::vector<std::string> &packageRoots = {});

        /// Reads URDF text; `source` names it in error messages and its folder is where relative
        /// mesh filenames start.
        static RobotModel fromUrdfString(const std::string &xml, const std::string &source,
                                         const std::vector<std::string> &packageRoots = {});

        /// The environment variable with more package roots for `package://` mesh URIs.
        static constexpr const char *kPackagePathVariable = "OMPL_PORTFOLIO_PACKAGE_PATH";

        const std::string &name() const { return name_; }
        const std::string &source() const { return source_; }
        const std::vector<Link> &links() const { return links_; }
        const std::vector<Joint> &joints() const { return joints_; }

        /// Index of a link or joint by name; throws (listing known names) when unknown.
        int linkIndex(const std::string &name) const;
        int jointIndex(const std::string &name) const;
        /// -1 when unknown.
        int findLink(const std::string &name) const;
        int findJoint(const std::string &name) const;

        /// Zero for each joint, clamped into its limits.
        std::vector<double> defaultConfiguration() const;

        /// Pose of every link in the root frame. `jointValues` has joints().size() entries,
        /// `linkPoses` links().size(). Does not allocate.
        void forwardKinematics(const double *jointValues, Eigen::Isometry3d *linkPoses) const;

        /// Convenience overload that allocates the result.
        std::vector<Eigen::Isometry3d> forwardKinematics(const std::vector<double> &jointValues) const;

        /// Transform of a joint's child relative to its parent for `value`.
        static Eigen::Isometry3d jointTransform(const Joint &joint, double value);

    private:
        std::string name_;
        std::string source_;
        std::vector<Link> links_; ///< links_[0] is the root
        std::vector<Joint> joints_;
    };
} // namespace ompl_portfolio::robot
