// Running independent tasks on several threads without letting the thread count change a
// result: each task writes only its own output, and a failure is reported the same way
// whatever the number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace tempo {

/// The threads to run `tasks` tasks on: `requested`, or with 0 the hardware's threads, never
/// more than there are tasks and at least one.
[[nodiscard]] inline std::size_t worker_count(std::size_t requested, std::size_t tasks) {
    std::size_t workers = requested;
    if (workers == 0) {
        workers = std::max<std::size_t>(1, std::thread::hardware_concurrency());
    }
    return std::max<std::size_t>(1, std::min(workers, tasks));
}

/// Runs task(0), …, task(count − 1) on `workers` threads (on this one when workers <= 1).
/// Tasks are claimed in increasing order and none is claimed after one fails, so every task
/// below the lowest failing one has run: rethrowing that one's exception is the same whatever
/// the thread count.
template <class Task>
void run_in_parallel(std::size_t count, std::size_t workers, const Task& task) {
    std::vector<std::exception_ptr> failures(count);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    const auto work = [&] {
        for (;;) {
            if (failed.load()) {
                return;
            }
            const std::size_t index = next.fetch_add(1);
            if (index >= count) {
                return;
            }
            try {
                task(index);
            } catch (...) {
                failures[index] = std::current_exception();
                failed.store(true);
            }
        }
    };
    if (workers <= 1) {
        work();
    } else {
        std::vector<std::thread> threads;
        threads.reserve(workers);
        for (std::size_t w = 0; w < workers; ++w) {
            threads.emplace_back(work);
        }
        for (std::thread& thread : threads) {
            thread.join();
        }
    }
    for (const std::exception_ptr& failure : failures) {
        if (failure) {
            std::rethrow_exception(failure);
        }
    }
}

} // namespace tempo
