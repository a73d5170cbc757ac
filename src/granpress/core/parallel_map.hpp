#pragma once
// Runs task(i) for i in [0, count) on `threads` threads. Each result goes to its own slot, so
// the output order never depends on the thread count. `progress(done)` is called from the
// calling thread about every 0.2 s and once at the end; `stop()` is polled between tasks
// (an interrupted run leaves the slots it did not reach untouched).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <thread>
#include <vector>

namespace granpress {

inline std::size_t parallel_for_each_index(std::size_t count, int threads, const std::function<void(std::size_t)>& task,
                                           const std::function<void(std::size_t)>& progress,
                                           const std::function<bool()>& stop) {
    std::atomic<std::size_t> next{0}, done{0};
    std::atomic<bool> stopped{false};
    auto worker = [&] {
        for (;;) {
            if (stopped.load(std::memory_order_relaxed)) return;
            const std::size_t i = next.fetch_add(1);
            if (i >= count) return;
            task(i);
            done.fetch_add(1);
        }
    };
    std::vector<std::thread> pool;
    const int extra = std::max(0, std::min<int>(threads, static_cast<int>(count)) - 1);
    for (int t = 0; t < extra; ++t) pool.emplace_back(worker);
    // With several threads the calling thread only watches progress and the stop flag while
    // `threads` workers run; with one it does the work itself, checking between tasks.
    if (extra == 0) {
        auto last = std::chrono::steady_clock::now();
        for (std::size_t i = 0; i < count; ++i) {
            if (stop()) {
                stopped = true;
                break;
            }
            task(i);
            done.fetch_add(1);
            if (std::chrono::steady_clock::now() - last > std::chrono::milliseconds(200)) {
                progress(done.load());
                last = std::chrono::steady_clock::now();
            }
        }
    } else {
        std::thread own(worker);
        while (done.load() < count && !stopped.load()) {
            std::this_thread::sleep_for(std::chrono::milliseconds(200));
            if (stop()) stopped = true;
            progress(done.load());
        }
        own.join();
    }
    for (auto& t : pool) t.join();
    progress(done.load());
    return done.load();
}

}  // namespace granpress
