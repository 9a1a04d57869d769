// SPDX-License-Identifier: BSD-3-Clause
#pragma once

// Private to the library: inference scratch shared by all threads.

#include <memory>
#include <mutex>
#include <vector>

namespace ompl_portfolio
{
    /// Scratch buffers that only grow, lent to one caller at a time. Unlike thread_local
    /// scratch, a new thread (ompl::tools::Benchmark starts one per run) reuses the buffers an
    /// earlier thread grew instead of allocating and faulting in its own; concurrent callers
    /// get one each. Taking and returning costs one uncontended lock each.
    template <typename Scratch> class ScratchPool
    {
    public:
        /// A scratch object on loan; given back when the lease ends (also on an exception).
        class Lease
        {
        public:
            Lease(ScratchPool &pool, std::unique_ptr<Scratch> scratch)
                : pool_(pool), scratch_(std::move(scratch))
            {
            }
            Lease(const Lease &) = delete;
            Lease &operator=(const Lease &) = delete;
            ~Lease() { pool_.giveBack(std::move(scratch_)); }
            Scratch &operator*() const { return *scratch_; }
            Scratch *operator->() const { return scratch_.get(); }

        private:
            ScratchPool &pool_;
            std::unique_ptr<Scratch> scratch_;
        };

        Lease take()
        {
            {
                std::lock_guard<std::mutex> lock(mutex_);
                if (!free_.empty())
                {
                    std::unique_ptr<Scratch> scratch = std::move(free_.back());
                    free_.pop_back();
                    return Lease(*this, std::move(scratch));
                }
            }
            return Lease(*this, std::make_unique<Scratch>());
        }

    private:
        void giveBack(std::unique_ptr<Scratch> scratch)
        {
            std::lock_guard<std::mutex> lock(mutex_);
            free_.push_back(std::move(scratch));
        }

        std::mutex mutex_;
        std::vector<std::unique_ptr<Scratch>> free_;
    };
} // namespace ompl_portfolio
