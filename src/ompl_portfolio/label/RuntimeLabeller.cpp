// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/label/RuntimeLabeller.h"

#include "ompl_portfolio/core/Error.h"
#include "ompl_portfolio/core/Hash.h"
#include "ompl_portfolio/label/WorkerPool.h"
#include "ompl_portfolio/planning/PlannerRegistry.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <deque>
#include <memory>
#include <thread>

#include <poll.h>
#include <unistd.h>

namespace ompl_portfolio
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        volatile std::sig_atomic_t stopRequested = 0;
        void requestStop(int)
        {
            stopRequested = 1;
        }

        /// Installs SIGINT/SIGTERM handlers (without SA_RESTART, so poll() wakes up) and
        /// ignores SIGPIPE for its lifetime.
        class SignalGuard
        {
        public:
            SignalGuard()
            {
                stopRequested = 0;
                struct sigaction action = {};
                action.sa_handler = requestStop;
                sigemptyset(&action.sa_mask);
                sigaction(SIGINT, &action, &oldInt_);
                sigaction(SIGTERM, &action, &oldTerm_);
                struct sigaction ignore = {};
                ignore.sa_handler = SIG_IGN;
                sigaction(SIGPIPE, &ignore, &oldPipe_);
            }
            ~SignalGuard()
            {
                sigaction(SIGINT, &oldInt_, nullptr);
                sigaction(SIGTERM, &oldTerm_, nullptr);
                sigaction(SIGPIPE, &oldPipe_, nullptr);
            }

        private:
            struct sigaction oldInt_, oldTerm_, oldPipe_;
        };

        double threadCpuSeconds()
        {
            timespec ts;
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
            return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
        }

        double secondsSince(Clock::time_point t)
        {
            return std::chrono::duration<double>(Clock::now() - t).count();
        }

        std::string formatDuration(double seconds)
        {
            const long s = std::lround(std::max(0.0, seconds));
            char buffer[32];
            if (s >= 3600)
                std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
            else
                std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
            return buffer;
        }

        /// A bar with rate and ETA on a terminal, a plain line every 10 s otherwise.
        class ProgressReporter
        {
        public:
            ProgressReporter(std::size_t total, ProgressStyle style) : total_(total), start_(Clock::now())
            {
                if (style == ProgressStyle::Automatic)
                    style = ::isatty(STDERR_FILENO) ? ProgressStyle::Bar : ProgressStyle::Lines;
                style_ = style;
            }

            void update(std::size_t done, bool force = false)
            {
                if (style_ == ProgressStyle::None)
                    return;
                const double interval = style_ == ProgressStyle::Bar ? 0.2 : 10.0;
                if (!force && secondsSince(last_) < interval)
                    return;
                last_ = Clock::now();
                const double elapsed = secondsSince(start_);
                const double rate = elapsed > 0 ? static_cast<double>(done) / elapsed : 0.0;
                const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
                const double fraction =
                    total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
                if (style_ == ProgressStyle::Bar)
                {
                    constexpr int width = 30;
                    const int filled = static_cast<int>(fraction * width);
                    std::fprintf(stderr, "\r[%s%s] %zu/%zu runs  %.1f runs/s  ETA %s ",
                                 std::string(filled, '#').c_str(), std::string(width - filled, '.').c_str(),
                                 done, total_, rate, formatDuration(eta).c_str());
                }
                else
                    std::fprintf(stderr, "label: %zu/%zu runs (%.0f%%), %.1f runs/s, ETA %s\n", done, total_,
                                 100.0 * fraction, rate, formatDuration(eta).c_str());
                std::fflush(stderr);
            }

            void finish(std::size_t done)
            {
                if (style_ == ProgressStyle::None)
                    return;
                update(done, true);
                if (style_ == ProgressStyle::Bar)
                    std::fprintf(stderr, "\n");
            }

        private:
            std::size_t total_;
            Clock::time_point start_;
            Clock::time_point last_{};
            ProgressStyle style_;
        };

        /// The runs still to do for one (problem, planner), in run order (the budget rule
        /// looks at consecutive runs).
        struct PairWork
        {
            int problem;
            int planner;
            std::vector<int> pending;
            std::size_t next{0};
            int trailingTimeouts{0};
        };

        bool exhaustsBudget(RunStatus status)
        {
            return isTimeoutLike(status) || status == RunStatus::Approximate;
        }

        RunStatus statusOf(const ompl::base::PlannerStatus &status, double wall, double timeout)
        {
            switch (static_cast<ompl::base::PlannerStatus::StatusType>(status))
            {
            case ompl::base::PlannerStatus::EXACT_SOLUTION:
                // A solution found after the deadline does not count.
                return wall <= timeout ? RunStatus::Exact : RunStatus::Timeout;
            case ompl::base::PlannerStatus::APPROXIMATE_SOLUTION:
                return RunStatus::Approximate;
            case ompl::base::PlannerStatus::INVALID_START:
                return RunStatus::InvalidStart;
            case ompl::base::PlannerStatus::INVALID_GOAL:
                return RunStatus::InvalidGoal;
            case ompl::base::PlannerStatus::CRASH:
            case ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE:
                return RunStatus::Crash;
            default:
                return RunStatus::Timeout;
            }
        }
    } // namespace

    bool inShard(const std::string &problemId, int index, int count)
    {
        return static_cast<int>(mix64(fnv1a64(problemId)) % static_cast<std::uint64_t>(count)) == index - 1;
    }

    std::uint32_t runSeed(const std::string &problemId, const std::string &planner, int runIndex)
    {
        const std::string key = problemId + '\0' + planner + '\0' + std::to_string(runIndex);
        const std::uint64_t h = fnv1a64(key);
        const auto seed = static_cast<std::uint32_t>((h ^ (h >> 32)) & 0x7fffffffU);
        return seed == 0 ? 1U : seed;
    }

    void validate(const LabelOptions &options)
    {
        if (options.planners.empty())
            throw Error("no planners given");
        for (std::size_t i = 0; i < options.planners.size(); ++i)
        {
            plannerFactories().get(options.planners[i]); // throws for an unknown name, listing the known ones
            for (std::size_t j = 0; j < i; ++j)
                if (options.planners[i] == options.planners[j])
                    throw Error("planner '" + options.planners[i] + "' is listed twice");
        }
        if (options.runs < 1)
            throw Error("--runs must be at least 1, got " + std::to_string(options.runs));
        if (!(options.timeoutSeconds > 0.0) || !std::isfinite(options.timeoutSeconds))
            throw Error("--timeout must be a positive number of seconds, got " +
                        std::to_string(options.timeoutSeconds));
        if (options.jobs < 0)
            throw Error("--jobs must be at least 1, got " + std::to_string(options.jobs));
        if (options.shardCount < 1 || options.shardIndex < 1 || options.shardIndex > options.shardCount)
            throw Error("--shard must be I/N with 1 <= I <= N, got " + std::to_string(options.shardIndex) +
                        "/" + std::to_string(options.shardCount));
        if (options.censorAfter < 0)
            throw Error("--censor-after must be 0 (off) or more, got " + std::to_string(options.censorAfter));
    }

    RunRecord executeRun(const Problem &problem, const std::string &plannerName, int runIndex,
                         double timeoutSeconds)
    {
        RunRecord record;
        record.problemId = problem.id();
        record.planner = plannerName;
        record.runIndex = runIndex;
        record.seed = runSeed(problem.id(), plannerName, runIndex);
        record.timeoutSeconds = timeoutSeconds;

        // OMPL warns when the seed changes after sampling started; reseeding is what we want
        // here (every RNG below is created after this call), so keep that message out.
        const auto level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(record.seed);
        ompl::msg::setLogLevel(level);

        const PlanningContext context = problem.planningContext();
        ompl::base::PlannerPtr planner = plannerFactories().get(plannerName)(context.si);
        planner->setProblemDefinition(context.pdef);
        planner->setup();
        context.resetValidityChecks();

        const auto start = Clock::now();
        const double cpuStart = threadCpuSeconds();
        try
        {
            const ompl::base::PlannerStatus status =
                planner->solve(ompl::base::timedPlannerTerminationCondition(timeoutSeconds));
            record.wallSeconds = secondsSince(start);
            record.status = statusOf(status, record.wallSeconds, timeoutSeconds);
        }
        catch (const std::exception &)
        {
            record.wallSeconds = secondsSince(start);
            record.status = RunStatus::Crash;
        }
        record.cpuSeconds = threadCpuSeconds() - cpuStart;
        record.validityChecks = context.validityChecks();
        return record;
    }

    LabelReport labelProblems(const std::vector<ProblemRecord> &problems, const std::string &databasePath,
                              const LabelOptions &options)
    {
        validate(options);
        const auto started = Clock::now();
        LabelReport report;
        report.jobs = options.jobs > 0 ? options.jobs
                                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));

        std::vector<ProblemRecord> shard;
        for (const ProblemRecord &record : problems)
            if (inShard(record.problem->id(), options.shardIndex, options.shardCount))
                shard.push_back(record);
        report.problems = shard.size();

        LabelDatabase db(databasePath, LabelDatabase::Mode::Create);
        const std::string timeoutText = std::to_string(options.timeoutSeconds);
        if (const auto stored = db.meta("timeout_s"))
        {
            if (std::abs(std::stod(*stored) - options.timeoutSeconds) > 1e-9)
                throw Error("label database '" + databasePath + "' was labelled with --timeout " + *stored +
                            "; labelling it with --timeout " + timeoutText + " would mix two budgets");
        }
        else
            db.setMeta("timeout_s", timeoutText);
        if (const auto stored = db.meta("censor_after"))
        {
            if (*stored != std::to_string(options.censorAfter))
                throw Error("label database '" + databasePath + "' was labelled with --censor-after " +
                            *stored + ", not " + std::to_string(options.censorAfter));
        }
        else
            db.setMeta("censor_after", std::to_string(options.censorAfter));
        db.addProblems(shard);

        // What is left: per (problem, planner), the run indices below --runs not yet stored.
        const auto existing = db.runIndex();
        std::deque<PairWork> queue;
        std::size_t total = 0;
        for (std::size_t p = 0; p < shard.size(); ++p)
            for (std::size_t k = 0; k < options.planners.size(); ++k)
            {
                PairWork work{static_cast<int>(p), static_cast<int>(k), {}, 0, 0};
                std::vector<bool> done(static_cast<std::size_t>(options.runs), false);
                auto it = existing.find({shard[p].problem->id(), options.planners[k]});
                if (it != existing.end())
                    for (const auto &[index, status] : it->second)
                        if (index >= 0 && index < options.runs) // validate() rejects < 0; never index with it
                        {
                            done[static_cast<std::size_t>(index)] = true;
                            ++report.alreadyDone;
                        }
                for (int r = 0; r < options.runs; ++r)
                    if (!done[static_cast<std::size_t>(r)])
                        work.pending.push_back(r);
                if (work.pending.empty())
                    continue;
                // Consecutive timeouts just before the first pending run carry over a restart.
                if (it != existing.end())
                    for (auto run = it->second.rbegin(); run != it->second.rend(); ++run)
                    {
                        if (run->first >= work.pending.front())
                            continue;
                        if (!exhaustsBudget(run->second))
                            break;
                        ++work.trailingTimeouts;
                    }
                total += work.pending.size();
                queue.push_back(std::move(work));
            }
        if (total == 0)
        {
            report.elapsedSeconds = secondsSince(started);
            return report;
        }

        SignalGuard signals;
        const std::vector<std::string> plannerNames = options.planners;
        const double timeout = options.timeoutSeconds;
        auto handler = [&shard, &plannerNames, timeout](const RunRequest &request)
        {
            ompl::msg::noOutputHandler();
            const RunRecord r = executeRun(*shard[static_cast<std::size_t>(request.problem)].problem,
                                           plannerNames[static_cast<std::size_t>(request.planner)],
                                           request.runIndex, timeout);
            RunReply reply{request.problem,
                           request.planner,
                           request.runIndex,
                           r.seed,
                           static_cast<std::int32_t>(r.status),
                           r.wallSeconds,
                           r.cpuSeconds,
                           r.validityChecks};
            return reply;
        };

        struct Slot
        {
            std::unique_ptr<WorkerProcess> worker;
            std::unique_ptr<PairWork> work;
            Clock::time_point runStart;
            bool busy{false};
        };
        const std::size_t workerCount =
            std::min<std::size_t>(static_cast<std::size_t>(report.jobs), queue.size());
        std::vector<Slot> slots(workerCount);
        for (Slot &slot : slots)
            slot.worker = std::make_unique<WorkerProcess>(handler);

        // Planners that overrun their limit by this much are killed (they ignore the
        // termination condition); the run is recorded as "killed".
        const double hardLimit = killLimitSeconds(timeout);
        ProgressReporter progress(total, options.progress);
        std::size_t recorded = 0;

        auto record = [&](const PairWork &work, int runIndex, RunStatus status, double wall, double cpu,
                          std::uint64_t checks)
        {
            RunRecord r;
            r.problemId = shard[static_cast<std::size_t>(work.problem)].problem->id();
            r.planner = plannerNames[static_cast<std::size_t>(work.planner)];
            r.runIndex = runIndex;
            r.seed = runSeed(r.problemId, r.planner, runIndex);
            r.status = status;
            r.wallSeconds = wall;
            r.cpuSeconds = cpu;
            r.validityChecks = checks;
            r.timeoutSeconds = timeout;
            db.insertRun(r);
            ++recorded;
        };

        // Give a slot its next run: continue its pair, or take the next pair from the queue.
        auto dispatch = [&](Slot &slot)
        {
            while (!slot.busy && !stopRequested)
            {
                if (!slot.work)
                {
                    if (queue.empty())
                        return;
                    slot.work = std::make_unique<PairWork>(std::move(queue.front()));
                    queue.pop_front();
                }
                PairWork &work = *slot.work;
                if (work.next >= work.pending.size())
                {
                    slot.work.reset();
                    continue;
                }
                if (options.censorAfter > 0 && work.trailingTimeouts >= options.censorAfter)
                {
                    for (; work.next < work.pending.size(); ++work.next, ++report.censored)
                        record(work, work.pending[work.next], RunStatus::Censored, timeout, 0.0, 0);
                    slot.work.reset();
                    continue;
                }
                const int runIndex = work.pending[work.next];
                const std::string &problemId = shard[static_cast<std::size_t>(work.problem)].problem->id();
                slot.worker->send(
                    {work.problem, work.planner, runIndex,
                     runSeed(problemId, plannerNames[static_cast<std::size_t>(work.planner)], runIndex)});
                slot.runStart = Clock::now();
                slot.busy = true;
            }
        };

        auto finishRun = [&](Slot &slot, RunStatus status, double wall, double cpu, std::uint64_t checks)
        {
            PairWork &work = *slot.work;
            record(work, work.pending[work.next], status, wall, cpu, checks);
            work.trailingTimeouts = exhaustsBudget(status) ? work.trailingTimeouts + 1 : 0;
            ++work.next;
            slot.busy = false;
        };

        db.begin();
        auto lastCommit = Clock::now();
        try
        {
            for (;;)
            {
                for (Slot &slot : slots)
                    dispatch(slot);
                std::vector<pollfd> fds;
                std::vector<Slot *> polled;
                for (Slot &slot : slots)
                    if (slot.busy)
                    {
                        fds.push_back({slot.worker->replyFd(), POLLIN, 0});
                        polled.push_back(&slot);
                    }
                if (fds.empty() || stopRequested)
                    break;
                const int ready = ::poll(fds.data(), fds.size(), 50);
                if (ready < 0 && errno != EINTR)
                    throw Error(std::string("poll failed: ") + std::strerror(errno));
                for (std::size_t i = 0; ready > 0 && i < fds.size(); ++i)
                {
                    if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR)))
                        continue;
                    Slot &slot = *polled[i];
                    RunReply reply;
                    if (slot.worker->receive(reply))
                    {
                        finishRun(slot, static_cast<RunStatus>(reply.status), reply.wallSeconds,
                                  reply.cpuSeconds, reply.validityChecks);
                        ++report.executed;
                        report.solveSeconds += reply.wallSeconds;
                    }
                    else if (!stopRequested)
                    {
                        // The planner took its worker down (e.g. a segfault): that run crashed.
                        finishRun(slot, RunStatus::Crash, secondsSince(slot.runStart), 0.0, 0);
                        ++report.executed;
                        slot.worker->restart();
                    }
                }
                for (Slot &slot : slots)
                    if (slot.busy && secondsSince(slot.runStart) > hardLimit)
                    {
                        slot.worker->restart();
                        const double wall = secondsSince(slot.runStart);
                        finishRun(slot, RunStatus::Killed, wall, 0.0, 0);
                        report.solveSeconds += wall; // spent inside solve(), not labeller overhead
                        ++report.executed;
                        ++report.killed;
                    }
                if (secondsSince(lastCommit) >= options.commitInterval)
                {
                    db.commit();
                    db.begin();
                    lastCommit = Clock::now();
                }
                progress.update(recorded);
            }
            db.commit();
        }
        catch (...)
        {
            db.rollback();
            throw;
        }
        slots.clear(); // stops the workers; runs in flight at a stop are simply not recorded
        progress.finish(recorded);
        report.interrupted = stopRequested != 0;
        report.elapsedSeconds = secondsSince(started);
        return report;
    }
} // namespace ompl_portfolio
