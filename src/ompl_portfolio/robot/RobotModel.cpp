// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/RobotModel.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/scene/MeshLoader.h"

#include <console_bridge/console.h>
#include <ompl/util/Console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <sstream>

namespace ompl_portfolio::robot
{
    namespace
    {
        /// Collects urdfdom's messages (it reports through console_bridge and returns null) so
        /// the one-line error can say what urdfdom found. console_bridge's handler is global,
        /// hence the mutex around a parse.
        class CapturingHandler : public console_bridge::OutputHandler
        {
        public:
            explicit CapturingHandler(const std::string &source) : source_(source) {}
            void log(const std::string &text, console_bridge::LogLevel level, const char *, int) override
            {
                if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
                {
                    // urdfdom reports the innermost problem first, then the enclosing elements.
                    errors += (errors.empty() ? "" : "; ") + text;
                }
                else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN)
                    OMPL_WARN("%s: urdfdom: %s", source_.c_str(), text.c_str());
            }
            std::string errors;

        private:
            const std::string &source_;
        };

        std::mutex &parseMutex()
        {
            static std::mutex m;
            return m;
        }

        Eigen::Isometry3d toIsometry(const urdf::Pose &pose)
        {
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
            t.linear() =
                Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                    .normalized()
                    .toRotationMatrix();
            return t;
        }

        std::string oneLine(std::string s)
        {
            for (char &c : s)
                if (c == '\n' || c == '\r')
                    c = ' ';
            while (!s.empty() && s.back() == ' ')
                s.pop_back();
            return s;
        }

        std::string knownNames(const std::vector<std::string> &names)
        {
            std::string out;
            for (const auto &n : names)
                out += (out.empty() ? "" : ", ") + n;
            return out;
        }

        /// The mesh files of one URDF: URIs resolved to paths, each file read once (links often
        /// share a mesh), so every shape of one file shares its triangles.
        class MeshFiles
        {
        public:
            MeshFiles(const std::string &source, const std::vector<std::string> &packageRoots)
              : source_(source), folder_(std::filesystem::path(source).parent_path()), roots_(packageRoots)
            {
                if (const char *variable = std::getenv(RobotModel::kPackagePathVariable))
                {
                    std::stringstream list(variable);
                    std::string root;
                    while (std::getline(list, root, ':'))
                        if (!root.empty())
                            roots_.push_back(root);
                }
            }

            std::shared_ptr<const TriangleMesh> load(const std::string &uri, const std::string &where)
            {
                const std::string path = resolve(uri, where);
                auto &mesh = loaded_[path];
                if (!mesh)
                {
                    // Only regular files: a device or FIFO named by a (hostile) URDF would never end.
                    if (!std::filesystem::is_regular_file(path))
                        throw Error(source_ + ": " + where + ": mesh '" + uri + "': no such file '" + path + "'");
                    try
                    {
                        mesh = std::make_shared<const TriangleMesh>(readTriangleMesh(path));
                    }
                    catch (const Error &e)
                    {
                        throw Error(source_ + ": " + where + ": " + e.what());
                    }
                }
                return mesh;
            }

        private:
            std::string resolve(const std::string &uri, const std::string &where) const
            {
                const std::string packageScheme = "package://", fileScheme = "file://";
                if (uri.rfind(fileScheme, 0) == 0)
                    return uri.substr(fileScheme.size());
                if (uri.rfind(packageScheme, 0) != 0)
                {
                    if (uri.find("://") != std::string::npos)
                        throw Error(source_ + ": " + where + ": mesh '" + uri +
                                    "': only package://, file:// and plain paths are supported");
                    const std::filesystem::path path(uri);
                    return (path.is_absolute() ? path : folder_ / path).string();
                }
                const std::string rest = uri.substr(packageScheme.size());
                const std::size_t slash = rest.find('/');
                if (slash == 0 || slash == std::string::npos || slash + 1 == rest.size())
                    throw Error(source_ + ": " + where + ": mesh '" + uri +
                                "': a package URI is package://PACKAGE/PATH");
                const std::string package = rest.substr(0, slash), relative = rest.substr(slash + 1);
                for (const std::string &root : roots_)
                {
                    const std::filesystem::path base(root);
                    if (std::filesystem::exists(base / package / relative))
                        return (base / package / relative).string();
                    if (base.filename() == package && std::filesystem::exists(base / relative))
                        return (base / relative).string();
                }
                throw Error(source_ + ": " + where + ": mesh '" + uri + "': package '" + package +
                            "' not found in the package roots (" + (roots_.empty() ? "none given" : knownNames(roots_)) +
                            "); pass packageRoots or set " + RobotModel::kPackagePathVariable);
            }

            const std::string &source_;
            std::filesystem::path folder_;
            std::vector<std::string> roots_;
            std::map<std::string, std::shared_ptr<const TriangleMesh>> loaded_;
        };
    } // namespace

    RobotModel RobotModel::fromUrdfFile(const std::string &path, const std::vector<std::string> &packageRoots)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw Error(path + ": cannot open URDF file");
        std::ostringstream text;
        text << in.rdbuf();
        return fromUrdfString(text.str(), path, packageRoots);
    }

    RobotModel RobotModel::fromUrdfString(const std::string &xml, const std::string &source,
                                          const std::vector<std::string> &packageRoots)
    {
        {
            // urdfdom's XML errors carry no line; TinyXML2's do.
            tinyxml2::XMLDocument doc;
            if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
                throw fileError(source, static_cast<std::size_t>(doc.ErrorLineNum()),
                                std::string("malformed URDF: not well-formed XML (") + doc.ErrorName() + ")");
        }
        urdf::ModelInterfaceSharedPtr urdfModel;
        {
            std::lock_guard<std::mutex> lock(parseMutex());
            CapturingHandler handler(source);
            console_bridge::OutputHandler *previous = console_bridge::getOutputHandler();
            console_bridge::useOutputHandler(&handler);
            try
            {
                urdfModel = urdf::parseURDF(xml);
            }
            catch (const std::exception &e)
            {
                handler.errors = e.what();
            }
            console_bridge::useOutputHandler(previous);
            // urdfdom drops some bad elements (e.g. `<box size="1 1"/>`) with an error message
            // and still returns a model: any error it reports makes the file malformed.
            if (!urdfModel || !handler.errors.empty())
                throw Error(source + ": malformed URDF: " +
                            oneLine(handler.errors.empty() ? "urdfdom could not parse it" : handler.errors));
        }

        RobotModel model;
        model.name_ = urdfModel->getName();
        model.source_ = source;
        const urdf::LinkConstSharedPtr root = urdfModel->getRoot();
        if (!root)
            throw Error(source + ": malformed URDF: no root link");

        MeshFiles meshFiles(source, packageRoots);
        // Breadth-first from the root: parents before children, so forward kinematics is one pass.
        std::vector<urdf::LinkConstSharedPtr> queue{root};
        for (std::size_t head = 0; head < queue.size(); ++head)
        {
            const urdf::LinkConstSharedPtr &ul = queue[head];
            Link link;
            link.name = ul->name;
            if (ul->parent_joint)
                link.parentJoint = model.findJoint(ul->parent_joint->name);
            for (const auto &collision : ul->collision_array)
            {
                if (!collision || !collision->geometry)
                    continue;
                CollisionShape shape;
                shape.origin = toIsometry(collision->origin);
                const urdf::Geometry &g = *collision->geometry;
                switch (g.type)
                {
                case urdf::Geometry::BOX:
                {
                    const auto &box = static_cast<const urdf::Box &>(g);
                    shape.kind = CollisionShape::Kind::Box;
                    shape.size = Eigen::Vector3d(box.dim.x, box.dim.y, box.dim.z);
                    break;
                }
                case urdf::Geometry::CYLINDER:
                {
                    const auto &cyl = static_cast<const urdf::Cylinder &>(g);
                    shape.kind = CollisionShape::Kind::Cylinder;
                    shape.size = Eigen::Vector3d(cyl.radius, cyl.length, 0.0);
                    break;
                }
                case urdf::Geometry::SPHERE:
                {
                    const auto &sphere = static_cast<const urdf::Sphere &>(g);
                    shape.kind = CollisionShape::Kind::Sphere;
                    shape.size = Eigen::Vector3d(sphere.radius, 0.0, 0.0);
                    break;
                }
                case urdf::Geometry::MESH:
                {
                    const auto &mesh = static_cast<const urdf::Mesh &>(g);
                    shape.kind = CollisionShape::Kind::Mesh;
                    shape.size = Eigen::Vector3d(mesh.scale.x, mesh.scale.y, mesh.scale.z);
                    shape.mesh = meshFiles.load(mesh.filename, "link '" + ul->name + "'");
                    break;
                }
                default:
                    throw Error(source + ": link '" + ul->name + "': unknown collision geometry type");
                }
                // urdfdom fills missing numbers with 0 (`<box size="1 1"/>` reads as 1 1 0), so a
                // degenerate primitive is the sign of a malformed attribute.
                const int used = shape.kind == CollisionShape::Kind::Box || shape.kind == CollisionShape::Kind::Mesh ? 3
                                 : shape.kind == CollisionShape::Kind::Cylinder ? 2
                                                                                : 1;
                if (!(shape.size.head(used).array() > 0.0).all() || !shape.size.allFinite())
                {
                    std::ostringstream size;
                    size << shape.size.head(used).transpose();
                    throw Error(source + ": link '" + ul->name + "': <collision> " +
                                (shape.kind == CollisionShape::Kind::Mesh ? "<mesh scale"
                                 : used == 3                              ? "<box size"
                                 : used == 2                              ? "<cylinder radius/length"
                                                                          : "<sphere radius") +
                                "> '" + size.str() + "' must be positive numbers");
                }
                link.shapes.push_back(shape);
            }
            model.links_.push_back(std::move(link));
            const int linkIndex = static_cast<int>(model.links_.size()) - 1;

            for (const auto &uj : ul->child_joints)
            {
                Joint joint;
                joint.name = uj->name;
                joint.parentLink = linkIndex;
                joint.origin = toIsometry(uj->parent_to_joint_origin_transform);
                const Eigen::Vector3d axis(uj->axis.x, uj->axis.y, uj->axis.z);
                switch (uj->type)
                {
                case urdf::Joint::FIXED:
                    joint.type = Joint::Type::Fixed;
                    break;
                case urdf::Joint::REVOLUTE:
                    joint.type = Joint::Type::Revolute;
                    break;
                case urdf::Joint::CONTINUOUS:
                    joint.type = Joint::Type::Continuous;
                    break;
                case urdf::Joint::PRISMATIC:
                    joint.type = Joint::Type::Prismatic;
                    break;
                default:
                    throw Error(source + ": joint '" + uj->name +
                                "': type not supported (revolute, continuous, prismatic, fixed)");
                }
                if (joint.movable())
                {
                    if (!(axis.norm() > 1e-9) || !axis.allFinite())
                        throw Error(source + ": joint '" + uj->name + "': <axis> has zero length");
                    joint.axis = axis.normalized();
                }
                if (joint.type == Joint::Type::Continuous)
                {
                    joint.lower = -std::numeric_limits<double>::infinity();
                    joint.upper = std::numeric_limits<double>::infinity();
                }
                else if (joint.movable())
                {
                    if (!uj->limits)
                        throw Error(source + ": joint '" + uj->name + "': <limit> missing");
                    joint.lower = uj->limits->lower;
                    joint.upper = uj->limits->upper;
                    if (!(joint.lower <= joint.upper) || !std::isfinite(joint.lower) ||
                        !std::isfinite(joint.upper))
                        throw Error(source + ": joint '" + uj->name + "': <limit> lower " +
                                    std::to_string(joint.lower) + " > upper " + std::to_string(joint.upper));
                }
                joint.childLink = -1; // set below, once the child link is created
                model.joints_.push_back(joint);
                queue.push_back(urdfModel->getLink(uj->child_link_name));
                if (!queue.back())
                    throw Error(source + ": joint '" + uj->name + "': unknown child link '" +
                                uj->child_link_name + "'");
            }
        }
        // Breadth-first order creates links in the order their parent joints were appended, so
        // link i + 1 is the child of joint i.
        for (std::size_t j = 0; j < model.joints_.size(); ++j)
            model.joints_[j].childLink = static_cast<int>(j) + 1;
        for (std::size_t l = 1; l < model.links_.size(); ++l)
            model.links_[l].parentJoint = static_cast<int>(l) - 1;
        return model;
    }

    int RobotModel::findLink(const std::string &name) const
    {
        for (std::size_t i = 0; i < links_.size(); ++i)
            if (links_[i].name == name)
                return static_cast<int>(i);
        return -1;
    }

    int RobotModel::findJoint(const std::string &name) const
    {
        for (std::size_t i = 0; i < joints_.size(); ++i)
            if (joints_[i].name == name)
                return static_cast<int>(i);
        return -1;
    }

    int RobotModel::linkIndex(const std::string &name) const
    {
        const int i = findLink(name);
        if (i < 0)
        {
            std::vector<std::string> names;
            for (const auto &l : links_)
                names.push_back(l.name);
            throw Error(source_ + ": unknown link '" + name + "' (known: " + knownNames(names) + ")");
        }
        return i;
    }

    int RobotModel::jointIndex(const std::string &name) const
    {
        const int i = findJoint(name);
        if (i < 0)
        {
            std::vector<std::string> names;
            for (const auto &j : joints_)
                names.push_back(j.name);
            throw Error(source_ + ": unknown joint '" + name + "' (known: " + knownNames(names) + ")");
        }
        return i;
    }

    std::vector<double> RobotModel::defaultConfiguration() const
    {
        std::vector<double> q(joints_.size(), 0.0);
        for (std::size_t i = 0; i < joints_.size(); ++i)
            if (joints_[i].type == Joint::Type::Revolute || joints_[i].type == Joint::Type::Prismatic)
                q[i] = std::min(std::max(0.0, joints_[i].lower), joints_[i].upper);
        return q;
    }

    Eigen::Isometry3d RobotModel::jointTransform(const Joint &joint, double value)
    {
        switch (joint.type)
        {
        case Joint::Type::Revolute:
        case Joint::Type::Continuous:
            return joint.origin * Eigen::AngleAxisd(value, joint.axis);
        case Joint::Type::Prismatic:
            return joint.origin * Eigen::Translation3d(value * joint.axis);
        case Joint::Type::Fixed:
            break;
        }
        return joint.origin;
    }

    void RobotModel::forwardKinematics(const double *jointValues, Eigen::Isometry3d *linkPoses) const
    {
        linkPoses[0] = Eigen::Isometry3d::Identity();
        for (std::size_t j = 0; j < joints_.size(); ++j)
        {
            const Joint &joint = joints_[j];
            linkPoses[joint.childLink] = linkPoses[joint.parentLink] * jointTransform(joint, jointValues[j]);
        }
    }

    std::vector<Eigen::Isometry3d> RobotModel::forwardKinematics(const std::vector<double> &jointValues) const
    {
        if (jointValues.size() != joints_.size())
            throw Error(source_ + ": forwardKinematics: " + std::to_string(jointValues.size()) +
                        " joint values, expected " + std::to_string(joints_.size()));
        std::vector<Eigen::Isometry3d> poses(links_.size());
        forwardKinematics(jointValues.data(), poses.data());
        return poses;
    }
} // namespace ompl_portfolio::robot
