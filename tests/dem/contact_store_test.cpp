// The contact store's rebuild against its definition: the new candidates, each with its old history
// if it had one, and the old pairs outside the list whose history is alive; sorted, and the same
// store from one thread and from a team of three (blocks of first particles merged apart).
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <random>

#include "granpress/dem/contact_store.hpp"
#include "on_threads.hpp"

using namespace granpress;
using namespace granpress::dem;

namespace {

using Pair = std::pair<std::uint32_t, std::uint32_t>;

std::vector<Pair> random_pairs(std::mt19937_64& rng, std::uint32_t particles, std::size_t count) {
    std::uniform_int_distribution<std::uint32_t> any(0, particles - 1);
    std::vector<Pair> out;
    while (out.size() < count) {
        const std::uint32_t a = any(rng), b = any(rng);
        if (a != b) out.emplace_back(std::min(a, b), std::max(a, b));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

PairContacts rebuilt(const PairContacts& old, const std::vector<Pair>& pairs, std::uint32_t particles, int threads) {
    return test::on_threads(threads, [&] {
        PairContacts store = old;
        store.rebuild(pairs, particles, threads > 1);
        return store;
    });
}

}  // namespace

TEST_CASE("a rebuilt contact store keeps the histories of its definition, on any team", "[dem][contact-store]") {
    std::mt19937_64 rng(11);
    for (const std::uint32_t particles : {3u, 40u, 700u}) {
        // An old store with some histories alive, and a new list that shares part of it.
        const std::vector<Pair> old_pairs = random_pairs(rng, particles, 3 * particles);
        PairContacts old;
        old.rebuild(old_pairs, particles);
        std::bernoulli_distribution alive(0.4);
        std::map<Pair, double> history_of;  // the alive ones, by their max overlap
        for (std::size_t k = 0; k < old.size(); ++k)
            if (alive(rng)) history_of[{old.first[k], old.second[k]}] = old.history[k].normal.max_overlap = 1e-6 * (k + 1);
        std::vector<Pair> pairs = random_pairs(rng, particles, 2 * particles);
        for (std::size_t k = 0; k < old_pairs.size(); k += 3) pairs.push_back(old_pairs[k]);
        std::sort(pairs.begin(), pairs.end());
        pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());

        std::vector<Pair> expected = pairs;
        for (const auto& [pair, overlap] : history_of) expected.push_back(pair);
        std::sort(expected.begin(), expected.end());
        expected.erase(std::unique(expected.begin(), expected.end()), expected.end());

        const PairContacts one = rebuilt(old, pairs, particles, 1);
        INFO(particles << " particles, " << one.size() << " pairs");
        REQUIRE(one.size() == expected.size());
        for (std::size_t k = 0; k < one.size(); ++k) {
            const Pair pair{one.first[k], one.second[k]};
            CHECK(pair == expected[k]);
            const auto it = history_of.find(pair);
            CHECK(one.history[k].normal.max_overlap == (it == history_of.end() ? 0.0 : it->second));
            CHECK(one.regime[k] == contact::Regime::separated);
        }
        for (const int threads : {2, 3}) {
            const PairContacts team = rebuilt(old, pairs, particles, threads);
            CHECK(team.first == one.first);
            CHECK(team.second == one.second);
            CHECK(team.particle_offset == one.particle_offset);
            CHECK(team.particle_entry == one.particle_entry);
            bool same_histories = team.history.size() == one.history.size();
            for (std::size_t k = 0; same_histories && k < one.size(); ++k)
                same_histories = team.history[k].normal.max_overlap == one.history[k].normal.max_overlap;
            CHECK(same_histories);
        }
    }
}

TEST_CASE("a rebuilt contact store holds what it uses, not what vector growth would leave", "[dem][contact-store]") {
    // The heap per particle (issue 4): a store that grows at a rebuild is sized to its pairs exactly.
    std::mt19937_64 rng(5);
    PairContacts store;
    store.rebuild(random_pairs(rng, 500, 600), 500);
    for (const std::size_t count : {700, 1500, 4000}) {
        store = rebuilt(store, random_pairs(rng, 500, count), 500, 2);
        INFO(store.size() << " pairs");
        CHECK(store.first.capacity() == store.size());
        CHECK(store.second.capacity() == store.size());
        CHECK(store.history.capacity() == store.size());
        CHECK(store.forces.capacity() == store.size());
        CHECK(store.normal_force.capacity() == store.size());
        CHECK(store.regime.capacity() == store.size());
    }
}
