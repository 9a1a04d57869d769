// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include "support/TempDirectory.h"

#include <string>
#include <vector>

#include <sys/types.h>

namespace ompl_portfolio::test
{
    /// How a child process ended and what it printed.
    struct ProcessResult
    {
        bool exited{false}; ///< ended by exit() rather than by a signal
        int exitCode{-1};   ///< valid if exited
        int signal{0};      ///< valid if !exited
        std::string out;
        std::string err;
    };

    /// A child process started with posix_spawn; stdin is /dev/null, stdout and stderr go to
    /// files in a private temporary directory so a chatty child can never block on a pipe.
    class ChildProcess
    {
    public:
        explicit ChildProcess(const std::vector<std::string> &arguments);
        /// Kills (SIGKILL) and reaps a child that is still running.
        ~ChildProcess();
        ChildProcess(const ChildProcess &) = delete;
        ChildProcess &operator=(const ChildProcess &) = delete;

        pid_t pid() const { return pid_; }
        /// True once the child has ended (reaps it without blocking).
        bool finished();
        void sendSignal(int signal);
        /// Block until the child ends.
        ProcessResult wait();

    private:
        void record(int status);

        TempDirectory outputDirectory_;
        pid_t pid_{-1};
        bool reaped_{false};
        ProcessResult result_;
    };

    /// Run a program to completion.
    ProcessResult runProcess(const std::vector<std::string> &arguments);

    /// Run the ompl_portfolio command-line program (the build's binary) with these arguments.
    ProcessResult runCli(const std::vector<std::string> &arguments);
    std::vector<std::string> cliCommand(const std::vector<std::string> &arguments);

    /// Number of '\n'-terminated lines; a trailing unterminated fragment counts as a line.
    std::size_t lineCount(const std::string &text);

    /// How a run ended and what it printed, for failure messages (stdout cut at 2000 characters).
    std::string describe(const ProcessResult &r);

    /// A failed command's contract: exit code 1 and one line on stderr naming each of `names`.
    void expectOneLineError(const ProcessResult &r, const std::vector<std::string> &names);
} // namespace ompl_portfolio::test
