// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/robot/SemanticDescription.h"

#include "ompl_portfolio/core/Error.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace ompl_portfolio::robot
{
    namespace
    {
        std::string attribute(const std::string &source, const tinyxml2::XMLElement &e, const char *name)
        {
            const char *value = e.Attribute(name);
            if (!value || !*value)
                throw fileError(source, static_cast<std::size_t>(e.GetLineNum()),
                                std::string("<") + e.Name() + "> missing attribute '" + name + "'");
            return value;
        }

        void checkLink(const std::string &source, const tinyxml2::XMLElement &e, const RobotModel &model,
                       const std::string &link)
        {
            if (model.findLink(link) < 0)
                throw fileError(source, static_cast<std::size_t>(e.GetLineNum()),
                                std::string("<") + e.Name() + ">: link '" + link + "' not in robot '" +
                                    model.name() + "'");
        }

        /// A joint named twice in one group (two overlapping chains, a chain and a <joint>) is
        /// one joint of the group, as MoveIt collects a group's joints into a set.
        void addJoint(SemanticDescription::Group &group, std::string joint)
        {
            if (std::find(group.joints.begin(), group.joints.end(), joint) == group.joints.end())
                group.joints.push_back(std::move(joint));
        }

        /// `<virtual_joint name= type= parent_frame= child_link=>`, checked against the model.
        SemanticDescription::VirtualJoint
        readVirtualJoint(const std::string &source, const tinyxml2::XMLElement &e, const RobotModel &model)
        {
            SemanticDescription::VirtualJoint joint;
            joint.name = attribute(source, e, "name");
            const auto line = static_cast<std::size_t>(e.GetLineNum());
            const std::string where = "<virtual_joint> '" + joint.name + "'";
            // srdfdom trims the type and compares it in lower case.
            std::string type = attribute(source, e, "type");
            type.erase(0, type.find_first_not_of(" \t\r\n"));
            type.erase(type.find_last_not_of(" \t\r\n") + 1);
            for (char &c : type)
                c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (type == "fixed")
                joint.type = SemanticDescription::VirtualJoint::Type::Fixed;
            else if (type == "planar")
                joint.type = SemanticDescription::VirtualJoint::Type::Planar;
            else if (type == "floating")
                joint.type = SemanticDescription::VirtualJoint::Type::Floating;
            else
                throw fileError(source, line,
                                where + ": unknown type '" + std::string(e.Attribute("type")) +
                                    "' (known: fixed, planar, floating)");
            joint.parentFrame = attribute(source, e, "parent_frame");
            joint.childLink = attribute(source, e, "child_link");
            checkLink(source, e, model, joint.childLink);
            const std::string &root = model.links().at(0).name;
            if (joint.childLink != root)
                throw fileError(source, line,
                                where + ": child_link '" + joint.childLink + "' is not the root link '" +
                                    root + "' of robot '" + model.name() + "'");
            if (model.findLink(joint.parentFrame) >= 0)
                throw fileError(source, line,
                                where + ": parent_frame '" + joint.parentFrame + "' is a link of robot '" +
                                    model.name() + "' (the parent is a frame outside the robot)");
            return joint;
        }
    } // namespace

    SemanticDescription SemanticDescription::fromFile(const std::string &path, const RobotModel &model)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw Error(path + ": cannot open SRDF file");
        std::ostringstream text;
        text << in.rdbuf();
        return fromString(text.str(), path, model);
    }

    SemanticDescription SemanticDescription::fromString(const std::string &xml, const std::string &source,
                                                        const RobotModel &model)
    {
        tinyxml2::XMLDocument doc;
        if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS)
            throw fileError(source, static_cast<std::size_t>(doc.ErrorLineNum()),
                            std::string("malformed SRDF: ") + doc.ErrorName());
        const tinyxml2::XMLElement *robot = doc.RootElement();
        if (!robot || std::string(robot->Name()) != "robot")
            throw fileError(source, robot ? static_cast<std::size_t>(robot->GetLineNum()) : 1,
                            "malformed SRDF: root element is not <robot>");

        SemanticDescription srdf;
        srdf.source = source;
        for (const tinyxml2::XMLElement *e = robot->FirstChildElement(); e; e = e->NextSiblingElement())
        {
            const std::string tag = e->Name();
            const auto line = static_cast<std::size_t>(e->GetLineNum());
            if (tag == "group")
            {
                Group group;
                group.name = attribute(source, *e, "name");
                for (const tinyxml2::XMLElement *c = e->FirstChildElement(); c; c = c->NextSiblingElement())
                {
                    const std::string childTag = c->Name();
                    if (childTag == "chain")
                    {
                        const std::string base = attribute(source, *c, "base_link");
                        const std::string tip = attribute(source, *c, "tip_link");
                        checkLink(source, *c, model, base);
                        checkLink(source, *c, model, tip);
                        try
                        {
                            for (auto &j : chainJoints(model, base, tip))
                                addJoint(group, std::move(j));
                        }
                        catch (const Error &)
                        {
                            throw fileError(source, static_cast<std::size_t>(c->GetLineNum()),
                                            "<chain>: link '" + tip + "' does not descend from '" + base +
                                                "'");
                        }
                    }
                    else if (childTag == "joint")
                    {
                        const std::string name = attribute(source, *c, "name");
                        const int j = model.findJoint(name);
                        if (j < 0)
                            throw fileError(source, static_cast<std::size_t>(c->GetLineNum()),
                                            "<joint>: joint '" + name + "' not in robot '" + model.name() +
                                                "'");
                        if (model.joints()[j].movable())
                            addJoint(group, name);
                    }
                    else
                        throw fileError(source, static_cast<std::size_t>(c->GetLineNum()),
                                        "<group> '" + group.name + "': <" + childTag +
                                            "> is not yet supported (use <chain> or <joint>)");
                }
                if (group.joints.empty())
                    throw fileError(source, line, "<group> '" + group.name + "' has no movable joints");
                srdf.groups.push_back(std::move(group));
            }
            else if (tag == "group_state")
            {
                GroupState state;
                state.name = attribute(source, *e, "name");
                state.group = attribute(source, *e, "group");
                for (const tinyxml2::XMLElement *c = e->FirstChildElement("joint"); c;
                     c = c->NextSiblingElement("joint"))
                {
                    const std::string name = attribute(source, *c, "name");
                    const std::string text = attribute(source, *c, "value");
                    if (model.findJoint(name) < 0)
                        throw fileError(source, static_cast<std::size_t>(c->GetLineNum()),
                                        "<joint>: joint '" + name + "' not in robot '" + model.name() + "'");
                    char *end = nullptr;
                    const double value = std::strtod(text.c_str(), &end);
                    if (end == text.c_str() || *end != '\0' || !std::isfinite(value))
                        throw fileError(source, static_cast<std::size_t>(c->GetLineNum()),
                                        "<joint> '" + name + "': value '" + text + "' is not a number");
                    state.values.emplace_back(name, value);
                }
                srdf.states.push_back(std::move(state));
            }
            else if (tag == "disable_collisions")
            {
                const std::string a = attribute(source, *e, "link1");
                const std::string b = attribute(source, *e, "link2");
                checkLink(source, *e, model, a);
                checkLink(source, *e, model, b);
                srdf.disabledCollisions.emplace_back(a, b);
            }
            else if (tag == "virtual_joint")
            {
                if (srdf.virtualJoint)
                    throw fileError(source, line,
                                    "<virtual_joint> '" + attribute(source, *e, "name") +
                                        "': a second virtual joint (the root link has one parent: '" +
                                        srdf.virtualJoint->name + "')");
                srdf.virtualJoint = readVirtualJoint(source, *e, model);
            }
            // end_effector, passive_joint, ...: not needed for planning here.
        }
        for (const auto &state : srdf.states)
        {
            bool found = false;
            for (const auto &g : srdf.groups)
                found = found || g.name == state.group;
            if (!found)
                throw Error(source + ": <group_state> '" + state.name + "': unknown group '" + state.group +
                            "'");
        }
        return srdf;
    }

    PlanningGroup SemanticDescription::planningGroup(const RobotModel &model, const std::string &name) const
    {
        std::string known;
        for (const auto &g : groups)
        {
            if (g.name == name)
                return PlanningGroup(model, g.name, g.joints);
            known += (known.empty() ? "" : ", ") + g.name;
        }
        throw Error(source + ": unknown group '" + name + "' (known: " + known + ")");
    }

    std::vector<double> SemanticDescription::configuration(const RobotModel &model,
                                                           const std::string &stateName,
                                                           std::vector<double> base) const
    {
        if (base.size() != model.joints().size())
            throw Error(source + ": configuration: " + std::to_string(base.size()) + " values, expected " +
                        std::to_string(model.joints().size()));
        std::string known;
        for (const auto &s : states)
        {
            if (s.name == stateName)
            {
                for (const auto &[joint, value] : s.values)
                    base[model.jointIndex(joint)] = value;
                return base;
            }
            known += (known.empty() ? "" : ", ") + s.name;
        }
        throw Error(source + ": unknown group state '" + stateName + "' (known: " + known + ")");
    }
} // namespace ompl_portfolio::robot
