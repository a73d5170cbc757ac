// The right-hand side and the event functions allocate nothing (issue 3): counted by replacing
// the global operator new for this test executable while a flag is set.
#include <catch2/catch.hpp>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "granpress/medium/cohort_paths.hpp"
#include "granpress/medium/compaction_problem.hpp"
#include "medium_test_material.hpp"

namespace {
std::atomic<bool> counting{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t size) {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    if (void* p = std::malloc(size ? size : 1)) return p;
    throw std::bad_alloc();
}
// These operators are the allocation functions (malloc inside, free here). GCC at -O1 inlines the
// replaced operator new into its callers and then takes free() on its result for a mismatch.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
// Every plain form is replaced together, so that no allocation from one allocator is freed by
// another (AddressSanitizer checks exactly that).
void* operator new[](std::size_t size) { return ::operator new(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    if (counting.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
    return std::malloc(size ? size : 1);
}
void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept { return ::operator new(size, tag); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

using namespace granpress;
using namespace granpress::medium;
using namespace granpress::medium::testing;

TEST_CASE("the right-hand side and the event functions allocate nothing", "[medium]") {
    Material m = test_material(0.5);
    m.wall_friction = 0.2;
    const MediumModel model = build_medium_model(m, test_settings(NormalModel::thornton_ning_capped, 12.0));
    CompactionProblem problem(model, DieColumn{10e-3, 3e-3, 0.2});
    std::vector<double> y(static_cast<std::size_t>(problem.size()), 0.0), ydot(y.size());
    std::vector<double> g(static_cast<std::size_t>(problem.root_count()));
    problem.set_stop_pressure(200e6);
    problem.begin_phase(Phase::load, 1.0, y.data());
    // Positive control: the counter sees an allocation.
    counting = true;
    { std::vector<int> probe(10); (void)probe; }
    counting = false;
    REQUIRE(allocations.load() == 1);
    allocations = 0;
    counting = true;
    for (double stretch : {0.99, 0.9, 0.8}) {
        problem.rhs(stretch, y.data(), ydot.data());
        problem.roots(stretch, y.data(), g.data());
    }
    counting = false;
    CHECK(allocations.load() == 0);
    CHECK(ydot[0] < 0.0);  // it did compute: the punch does work on loading
}

TEST_CASE("the cohort-wise march allocates nothing once its stores are built", "[medium][cohortwise]") {
    Material m = test_material(0.5);
    m.wall_friction = 0.2;
    const MediumModel model = build_medium_model(m, test_settings(NormalModel::thornton_ning_capped, 12.0));
    CompactionProblem problem(model, DieColumn{10e-3, 3e-3, 0.2});
    CohortPaths paths(model, problem);
    std::vector<double> y(static_cast<std::size_t>(problem.size()), 0.0);
    problem.begin_phase(Phase::load, 1.0, y.data());
    allocations = 0;
    counting = true;
    paths.begin_phase(1.0, y.data());
    double axial = 0.0;
    for (int i = 1; i <= 100; ++i) axial = paths.advance(1.0 - 0.0035 * i).stress.axial;  // events, caps, births
    const double inside = paths.bed_at(0.6517).stress.axial;
    paths.write_state(0.6517, y.data());
    counting = false;
    CHECK(allocations.load() == 0);
    CHECK(axial > 1e8);  // it did compute: about 200 MPa at λ = 0.65
    CHECK(inside < axial);
    SolverStats stats;
    paths.add_stats(stats);
    CHECK(stats.events > 0);
}
