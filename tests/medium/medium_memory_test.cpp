// A medium too large for the memory budget is refused before its cohorts are allocated (issue 7).
#include <catch2/catch.hpp>

#include "granpress/core/error.hpp"
#include "granpress/core/memory_budget.hpp"
#include "medium_test_material.hpp"

using namespace granpress;
using namespace granpress::medium;

TEST_CASE("build_medium_model refuses a cohort count beyond the memory budget, naming the node counts",
          "[medium][memory]") {
    MediumSettings s = testing::test_settings(NormalModel::thornton_ning_capped, 12.0);
    s.orientation_nodes = 1024;
    s.gap_nodes = 1024;
    set_memory_budget(std::size_t{256} << 20);
    std::string message;
    try {
        (void)build_medium_model(testing::test_material(), s);
    } catch (const InputError& e) {
        message = e.what();
    }
    set_memory_budget(0);
    CHECK_THAT(message, Catch::Contains("cohorts"));
    CHECK_THAT(message, Catch::Contains("1024 orientation nodes"));
    CHECK_THAT(message, Catch::Contains("reduce size_classes, gap_nodes or orientation_nodes"));
    // Under an ample budget the same request is built.
    s.orientation_nodes = 64;
    s.gap_nodes = 8;
    set_memory_budget(std::size_t{256} << 20);
    CHECK_NOTHROW(build_medium_model(testing::test_material(), s));
    set_memory_budget(0);
}
