// SPDX-License-Identifier: BSD-3-Clause
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <functional>

namespace ompl_portfolio
{
    /// What the labeller asks a worker to do: one run of one planner on one problem.
    struct RunRequest
    {
        std::int32_t problem;
        std::int32_t planner;
        std::int32_t runIndex;
        std::uint32_t seed;
    };

    /// What a worker answers. Fixed-size and smaller than PIPE_BUF, so pipe writes are atomic.
    struct RunReply
    {
        std::int32_t problem;
        std::int32_t planner;
        std::int32_t runIndex;
        std::uint32_t seed;
        std::int32_t status; ///< a RunStatus
        double wallSeconds;
        double cpuSeconds;
        std::uint64_t validityChecks;
    };

    /// One forked worker process that answers RunRequests with RunReplies over two pipes.
    /// Planners run in a separate process so the labeller can enforce its wall-clock limit with
    /// SIGKILL (some planners do not stop promptly) and survive a planner that crashes. The
    /// worker dies with its parent (PR_SET_PDEATHSIG), so a killed labeller leaves no orphans.
    class WorkerProcess
    {
    public:
        using Handler = std::function<RunReply(const RunRequest &)>;

        explicit WorkerProcess(Handler handler);
        ~WorkerProcess();
        WorkerProcess(const WorkerProcess &) = delete;
        WorkerProcess &operator=(const WorkerProcess &) = delete;

        void send(const RunRequest &request);
        /// File descriptor to poll() for a reply.
        int replyFd() const { return fromWorker_; }
        /// Read the pending reply; false if the worker died (EOF) instead.
        bool receive(RunReply &reply);
        /// SIGKILL the worker and start a fresh one.
        void restart();

    private:
        void spawn();
        void stop();

        Handler handler_;
        pid_t pid_{-1};
        int toWorker_{-1};
        int fromWorker_{-1};
    };
} // namespace ompl_portfolio
