// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/problems/ProblemFile.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/FileIO.h"
#include "ompl_portfolio/problems/ProblemFamily.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <set>

#include <unistd.h>

namespace ompl_portfolio
{
    std::vector<ProblemRecord> readProblemFile(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw Error("cannot read problem file '" + path + "': " + std::strerror(errno));
        std::vector<ProblemRecord> records;
        std::set<std::string> ids;
        std::string line;
        std::size_t number = 0;
        while (std::getline(in, line))
        {
            ++number;
            if (!line.empty() && line.back() == '\r')
                line.pop_back();
            if (line.find_first_not_of(" \t") == std::string::npos)
                continue;
            ProblemRecord record;
            try
            {
                record.problem = problemFromLine(line);
            }
            catch (const Error &e)
            {
                throw fileError(path, number, e.what());
            }
            if (!ids.insert(record.problem->id()).second)
                throw fileError(path, number, "duplicate problem id '" + record.problem->id() + "'");
            record.line = line;
            records.push_back(std::move(record));
        }
        if (in.bad())
            throw Error("error reading problem file '" + path + "': " + std::strerror(errno));
        return records;
    }

    const ProblemRecord &findProblem(const std::vector<ProblemRecord> &records, const std::string &id,
                                     const std::string &path)
    {
        for (const ProblemRecord &record : records)
            if (record.problem->id() == id)
                return record;
        throw Error("unknown problem id '" + id + "' in problem file '" + path + "' (" +
                    std::to_string(records.size()) + " problems" +
                    (records.empty() ? "" : ", the first is '" + records.front().problem->id() + "'") + ")");
    }

    void writeProblemFile(const std::string &path, const std::vector<ProblemPtr> &problems)
    {
        std::string text;
        for (const ProblemPtr &problem : problems)
            text += problem->toJsonLine() + '\n';
        writeFileAtomically(path, text, "problem file");
    }

    void writeProblemFile(const std::string &path, const std::vector<Nav2dProblem> &problems)
    {
        std::string text;
        for (const Nav2dProblem &problem : problems)
            text += toJsonLine(problem) + '\n';
        writeFileAtomically(path, text, "problem file");
    }
} // namespace ompl_portfolio
