// The split of a loop between threads: its parts always cover the loop once, and rebalancing by
// measured times levels them on uneven work (a cost model with an exact balanced cut).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstddef>

#include "granpress/dem/thread_balance.hpp"

using granpress::dem::ThreadBalance;

namespace {

// Every part joins the next: together they are [0, n), each item in exactly one.
bool parts_cover(const ThreadBalance& b, int threads, std::size_t n) {
    std::size_t next = 0;
    for (int t = 0; t < threads; ++t) {
        const ThreadBalance::Range r = b.range(t, threads, n);
        if (r.begin != next || r.end < r.begin) return false;
        next = r.end;
    }
    return next == n;
}

// Time of the items [a, b) of [0, 1) when the cost per item grows as 1 + 3x (the far end costs 4×).
double cost(double a, double b) { return (b - a) + 1.5 * (b * b - a * a); }

}  // namespace

TEST_CASE("a new balance splits into equal parts that cover the loop", "[dem][thread_balance]") {
    ThreadBalance b;
    b.prepare(2);
    CHECK(b.range(0, 2, 10).begin == 0);
    CHECK(b.range(0, 2, 10).end == 5);
    CHECK(b.range(1, 2, 10).end == 10);
    for (int threads : {1, 2, 3, 5})
        for (std::size_t n : {0, 1, 2, 7, 1000}) {
            b.prepare(threads);
            CHECK(parts_cover(b, threads, n));
        }
}

TEST_CASE("a team that was not prepared gets equal parts, and its times are not taken", "[dem][thread_balance]") {
    ThreadBalance b;
    b.prepare(2);
    b.record(0, 3, 9.0);  // a team of 3: not the prepared one
    b.record(1, 3, 1.0);
    b.rebalance();
    CHECK(b.cut(1) == 0.5);
    CHECK(b.range(1, 3, 9).begin == 3);
    CHECK(b.range(2, 3, 9).begin == 6);
    CHECK(parts_cover(b, 3, 9));
}

TEST_CASE("the cut moves halfway to where the times would have been equal", "[dem][thread_balance]") {
    ThreadBalance b;
    b.prepare(2);
    b.record(0, 2, 3.0);  // the first half took 3 s, the second 1 s:
    b.record(1, 2, 1.0);  // equal times at 2/3 of the first half, i.e. at 1/3
    b.rebalance();
    CHECK(b.cut(1) == Approx(0.5 * (0.5 + 1.0 / 3.0)).epsilon(1e-15));
    CHECK(parts_cover(b, 2, 1001));
}

TEST_CASE("rebalancing levels the threads' times on uneven work", "[dem][thread_balance]") {
    for (int threads : {2, 3, 4}) {
        ThreadBalance b;
        b.prepare(threads);
        auto times = [&](int t) { return cost(b.cut(t), b.cut(t + 1)); };
        auto spread = [&] {
            double lo = 1e300, hi = 0.0;
            for (int t = 0; t < threads; ++t) {
                lo = std::min(lo, times(t));
                hi = std::max(hi, times(t));
            }
            return hi / lo - 1.0;
        };
        const double before = spread();
        for (int pass = 0; pass < 30; ++pass) {
            for (int t = 0; t < threads; ++t) b.record(t, threads, times(t));
            b.rebalance();
        }
        INFO(threads << " threads: spread " << before << " -> " << spread());
        CHECK(before > 0.3);
        CHECK(spread() < 1e-6);
        CHECK(parts_cover(b, threads, 5000));
    }
}

TEST_CASE("one stalled pass cannot squeeze a part to nothing", "[dem][thread_balance]") {
    ThreadBalance b;
    b.prepare(2);
    for (int pass = 0; pass < 10; ++pass) {
        b.record(0, 2, 1.0);
        b.record(1, 2, 0.0);  // a thread that did nothing measurable
        b.rebalance();
    }
    CHECK(b.cut(1) == Approx(0.125 / 2));  // an eighth of an equal share is left
    CHECK(b.range(0, 2, 1000).end - b.range(0, 2, 1000).begin >= 62);
    CHECK(parts_cover(b, 2, 1000));
}
