// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "ompl_portfolio/problems/Nav2dProblem.h"
#include "ompl_portfolio/problems/Problem.h"

#include <string>
#include <vector>

namespace ompl_portfolio
{
    /// A problem of any registered family as read from a file, with the exact bytes of its line
    /// (its identity in the label database).
    struct ProblemRecord
    {
        ProblemPtr problem;
        std::string line;
    };

    /// Read a JSON Lines problem file (docs/formats.md) of any registered families (each line's
    /// `family` picks its reader, problemFromLine()). Blank lines are skipped. Throws Error
    /// "FILE:LINE: what" for an unreadable file, a malformed or truncated line, or a duplicate id.
    std::vector<ProblemRecord> readProblemFile(const std::string &path);

    /// The problem of `records` (read from `path`) with this id; throws Error naming the id, the
    /// file and the number of problems in it if there is none.
    const ProblemRecord &findProblem(const std::vector<ProblemRecord> &records, const std::string &id,
                                     const std::string &path);

    /// Write problems, one line each, atomically: a temporary file beside `path` is renamed
    /// over it, so a failed or killed write never leaves a half-written file.
    void writeProblemFile(const std::string &path, const std::vector<ProblemPtr> &problems);
    /// The same for nav2d problems.
    void writeProblemFile(const std::string &path, const std::vector<Nav2dProblem> &problems);
} // namespace ompl_portfolio
