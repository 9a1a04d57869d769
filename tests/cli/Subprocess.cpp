// SPDX-License-Identifier: BSD-3-Clause
#include "cli/Subprocess.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

extern char **environ;

#ifndef OMPL_PORTFOLIO_CLI
#error "OMPL_PORTFOLIO_CLI must be defined as the path of the ompl_portfolio program"
#endif

namespace ompl_portfolio::test
{
    ChildProcess::ChildProcess(const std::vector<std::string> &arguments)
    {
        if (arguments.empty())
            throw std::invalid_argument("ChildProcess needs a program");
        std::vector<char *> argv;
        for (const std::string &argument : arguments)
            argv.push_back(const_cast<char *>(argument.c_str()));
        argv.push_back(nullptr);

        const std::string outPath = outputDirectory_.file("stdout");
        const std::string errPath = outputDirectory_.file("stderr");
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, outPath.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, errPath.c_str(),
                                         O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int rc = ::posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (rc != 0)
            throw std::runtime_error("cannot start '" + arguments[0] + "': " + std::strerror(rc));
    }

    ChildProcess::~ChildProcess()
    {
        if (!reaped_ && pid_ > 0)
        {
            ::kill(pid_, SIGKILL);
            wait();
        }
    }

    void ChildProcess::record(int status)
    {
        reaped_ = true;
        result_.exited = WIFEXITED(status);
        result_.exitCode = result_.exited ? WEXITSTATUS(status) : -1;
        result_.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
        result_.out = readBytes(outputDirectory_.file("stdout"));
        result_.err = readBytes(outputDirectory_.file("stderr"));
    }

    bool ChildProcess::finished()
    {
        if (reaped_)
            return true;
        int status = 0;
        const pid_t r = ::waitpid(pid_, &status, WNOHANG);
        if (r == pid_)
            record(status);
        return reaped_;
    }

    void ChildProcess::sendSignal(int signal)
    {
        if (!reaped_)
            ::kill(pid_, signal);
    }

    ProcessResult ChildProcess::wait()
    {
        if (!reaped_)
        {
            int status = 0;
            pid_t r;
            while ((r = ::waitpid(pid_, &status, 0)) < 0 && errno == EINTR)
            {
            }
            if (r != pid_)
                throw std::runtime_error(std::string("waitpid failed: ") + std::strerror(errno));
            record(status);
        }
        return result_;
    }

    ProcessResult runProcess(const std::vector<std::string> &arguments)
    {
        ChildProcess child(arguments);
        return child.wait();
    }

    std::vector<std::string> cliCommand(const std::vector<std::string> &arguments)
    {
        std::vector<std::string> command{OMPL_PORTFOLIO_CLI};
        command.insert(command.end(), arguments.begin(), arguments.end());
        return command;
    }

    ProcessResult runCli(const std::vector<std::string> &arguments)
    {
        return runProcess(cliCommand(arguments));
    }

    std::size_t lineCount(const std::string &text)
    {
        const auto newlines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
        return newlines + (!text.empty() && text.back() != '\n' ? 1 : 0);
    }

    std::string describe(const ProcessResult &r)
    {
        return "exit " + std::to_string(r.exitCode) + " signal " + std::to_string(r.signal) +
               "\nstdout: " + r.out.substr(0, 2000) + "\nstderr: " + r.err;
    }

    void expectOneLineError(const ProcessResult &r, const std::vector<std::string> &names)
    {
        EXPECT_TRUE(r.exited && r.exitCode == 1) << describe(r);
        EXPECT_EQ(lineCount(r.err), 1U) << describe(r);
        for (const std::string &name : names)
            EXPECT_NE(r.err.find(name), std::string::npos)
                << "stderr does not name '" << name << "': " << r.err;
    }
} // namespace ompl_portfolio::test
