#pragma once
// How one loop over [0, n) is split between the OpenMP threads: by measured time, not by count.
// The work per item is uneven and clustered in space, particles being numbered by layers: a pair
// that touches costs a contact law, one that does not a distance; a particle on a punch adds a wall
// contact. While the column fills, its bottom is in contact and its top falls free; under a fast
// punch the top layer holds three times the wall contacts of the bottom one. Equal counts then
// left a thread waiting at every barrier (issue 4). Which thread takes an item never changes a
// result: every item writes only its own slots, and the sums run in a fixed order elsewhere. So
// the split may follow the clock without touching the bits.
#include <algorithm>
#include <cstddef>
#include <vector>

namespace granpress::dem {

class ThreadBalance {
public:
    struct Range {
        std::size_t begin, end;
    };

    // Outside the parallel region, for the team about to start: equal shares when its size changed.
    void prepare(int threads) {
        if (static_cast<int>(seconds_.size()) == threads) return;
        seconds_.assign(static_cast<std::size_t>(threads), 0.0);
        cut_.resize(static_cast<std::size_t>(threads) + 1);
        for (int t = 0; t <= threads; ++t) cut_[static_cast<std::size_t>(t)] = static_cast<double>(t) / threads;
    }

    // Thread t's part of [0, n) in a team of `threads` (equal shares if not the prepared team).
    Range range(int t, int threads, std::size_t n) const {
        auto at = [&](int i) {
            const double f = prepared(threads) ? cut_[static_cast<std::size_t>(i)] : static_cast<double>(i) / threads;
            return i == threads ? n : std::min(n, static_cast<std::size_t>(f * static_cast<double>(n)));
        };
        return {at(t), at(t + 1)};
    }

    // By each thread of the team, the time its part of the pass took.
    void record(int t, int threads, double seconds) {
        if (prepared(threads)) seconds_[static_cast<std::size_t>(t)] = seconds;
    }

    // By one thread after the pass: moves the cuts halfway towards the split that would have given
    // every thread the same time, were the work spread evenly inside each thread's part. Halfway,
    // so that one preempted pass does not throw the split over; never below an eighth of an equal share.
    void rebalance() {
        const std::size_t threads = seconds_.size();
        if (threads < 2) return;
        double total = 0.0;
        for (const double s : seconds_) total += s;
        if (!(total > 0.0)) return;
        std::vector<double>& target = scratch_;
        target.assign(threads + 1, 1.0);
        target[0] = 0.0;
        double reached = 0.0;  // time of the parts before part t
        std::size_t t = 0;
        for (std::size_t k = 1; k < threads; ++k) {
            const double goal = total * static_cast<double>(k) / static_cast<double>(threads);
            while (t + 1 < threads && reached + seconds_[t] < goal) reached += seconds_[t++];
            const double share = seconds_[t] > 0.0 ? std::clamp((goal - reached) / seconds_[t], 0.0, 1.0) : 0.0;
            target[k] = cut_[t] + share * (cut_[t + 1] - cut_[t]);
        }
        const double least = 0.125 / static_cast<double>(threads);
        for (std::size_t k = 1; k < threads; ++k) {
            const double room = 1.0 - least * static_cast<double>(threads - k);  // for the parts after k
            cut_[k] = std::clamp(0.5 * (cut_[k] + target[k]), cut_[k - 1] + least, room);
        }
    }

    // Where part t starts, as a fraction of n (t = 0 … threads).
    double cut(int t) const { return cut_[static_cast<std::size_t>(t)]; }

private:
    bool prepared(int threads) const { return static_cast<int>(seconds_.size()) == threads; }

    std::vector<double> cut_;      // threads + 1 fractions of n, from 0 to 1
    std::vector<double> seconds_;  // of the last pass, per thread
    std::vector<double> scratch_;
};

}  // namespace granpress::dem
