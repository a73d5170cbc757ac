#pragma once
// `run()` on `threads` OpenMP threads (the count restored after), checking that a team really has
// that many, so that the threaded paths are the ones compared.
#include <catch2/catch.hpp>

#include <omp.h>

namespace granpress::test {

template <class Run> auto on_threads(int threads, Run&& run) {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    int team = 0;
#pragma omp parallel
    {
#pragma omp single
        team = omp_get_num_threads();
    }
    CHECK(team == threads);
    auto result = run();
    omp_set_num_threads(saved);
    return result;
}

}  // namespace granpress::test
