// Requests that cannot fit are refused before allocation, with the estimate (issue 7).
#include <catch2/catch.hpp>

#include "granpress/core/error.hpp"
#include "granpress/core/memory_budget.hpp"

using namespace granpress;

namespace {
// Restores the unlimited default whatever the test does.
struct BudgetGuard {
    explicit BudgetGuard(std::size_t bytes) { set_memory_budget(bytes); }
    ~BudgetGuard() { set_memory_budget(0); }
};
}  // namespace

TEST_CASE("require_memory: refuses above the budget with the estimate, the budget and the advice", "[core][memory]") {
    const BudgetGuard guard(std::size_t{1} << 30);  // 1 GiB
    CHECK_NOTHROW(require_memory(0.5 * (1 << 30), "a small job", "nothing"));
    try {
        require_memory(3.0 * (1 << 30), "a bed of 3 granules", "reduce particle_count");
        FAIL("no InputError");
    } catch (const InputError& e) {
        CHECK(std::string(e.what()) ==
              "a bed of 3 granules needs about 3 GiB of memory, more than the 1 GiB available; reduce particle_count");
    }
}

TEST_CASE("require_memory: no budget set means no limit, the machine reports some memory", "[core][memory]") {
    const BudgetGuard guard(0);
    CHECK_NOTHROW(require_memory(1e18, "anything", "nothing"));
    CHECK(available_memory_bytes() > (std::size_t{64} << 20));
}
