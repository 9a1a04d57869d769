// SPDX-License-Identifier: BSD-3-Clause
#include "ompl_portfolio/label/WorkerPool.h"

#include "ompl_portfolio/core/Error.h"

#include <cerrno>
#include <csignal>
#include <cstring>

#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace ompl_portfolio
{
    namespace
    {
        /// Read or write exactly n bytes; false on EOF or error.
        bool readAll(int fd, void *data, std::size_t n)
        {
            auto *p = static_cast<char *>(data);
            while (n > 0)
            {
                const ssize_t r = ::read(fd, p, n);
                if (r < 0 && errno == EINTR)
                    continue;
                if (r <= 0)
                    return false;
                p += r;
                n -= static_cast<std::size_t>(r);
            }
            return true;
        }

        bool writeAll(int fd, const void *data, std::size_t n)
        {
            const auto *p = static_cast<const char *>(data);
            while (n > 0)
            {
                const ssize_t w = ::write(fd, p, n);
                if (w < 0 && errno == EINTR)
                    continue;
                if (w <= 0)
                    return false;
                p += w;
                n -= static_cast<std::size_t>(w);
            }
            return true;
        }
    } // namespace

    WorkerProcess::WorkerProcess(Handler handler) : handler_(std::move(handler))
    {
        spawn();
    }

    WorkerProcess::~WorkerProcess()
    {
        stop();
    }

    void WorkerProcess::spawn()
    {
        int requests[2], replies[2];
        if (::pipe(requests) != 0)
            throw Error(std::string("cannot create worker pipe: ") + std::strerror(errno));
        if (::pipe(replies) != 0)
        {
            ::close(requests[0]);
            ::close(requests[1]);
            throw Error(std::string("cannot create worker pipe: ") + std::strerror(errno));
        }
        const pid_t parent = ::getpid();
        const pid_t pid = ::fork();
        if (pid < 0)
            throw Error(std::string("cannot fork a labelling worker: ") + std::strerror(errno));
        if (pid == 0)
        {
            // Worker: die with the labeller, answer requests until the pipe closes. _exit skips
            // the parent's atexit handlers and destructors (its database connection among them).
            ::prctl(PR_SET_PDEATHSIG, SIGKILL);
            if (::getppid() != parent)
                ::_exit(0);
            // Stopping is the labeller's job (it kills workers with SIGKILL); a Ctrl-C or a
            // SIGTERM sent to the whole process group must not look like a planner crash.
            std::signal(SIGINT, SIG_IGN);
            std::signal(SIGTERM, SIG_IGN);
            ::close(requests[1]);
            ::close(replies[0]);
            RunRequest request;
            while (readAll(requests[0], &request, sizeof request))
            {
                RunReply reply = handler_(request);
                if (!writeAll(replies[1], &reply, sizeof reply))
                    break;
            }
            ::_exit(0);
        }
        ::close(requests[0]);
        ::close(replies[1]);
        pid_ = pid;
        toWorker_ = requests[1];
        fromWorker_ = replies[0];
    }

    void WorkerProcess::stop()
    {
        if (toWorker_ >= 0)
            ::close(toWorker_);
        if (fromWorker_ >= 0)
            ::close(fromWorker_);
        toWorker_ = fromWorker_ = -1;
        if (pid_ > 0)
        {
            ::kill(pid_, SIGKILL);
            while (::waitpid(pid_, nullptr, 0) < 0 && errno == EINTR)
            {
            }
        }
        pid_ = -1;
    }

    void WorkerProcess::restart()
    {
        stop();
        spawn();
    }

    void WorkerProcess::send(const RunRequest &request)
    {
        if (!writeAll(toWorker_, &request, sizeof request))
            throw Error(std::string("labelling worker does not accept work: ") + std::strerror(errno));
    }

    bool WorkerProcess::receive(RunReply &reply)
    {
        return readAll(fromWorker_, &reply, sizeof reply);
    }
} // namespace ompl_portfolio
