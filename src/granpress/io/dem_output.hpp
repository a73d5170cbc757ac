#pragma once
// Tables and the summary of a DEM die run (issue 4, DESIGN 3.1): curve.csv, contacts_NNNN.csv
// and summary.json. Pressures: compression positive.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "granpress/dem/die_compaction.hpp"
#include "granpress/io/csv.hpp"

namespace granpress::io {

// One snapshot the run wrote (particles_NNNN.vtu and contacts_NNNN.csv), for particles.pvd and
// summary.json; a checkpoint keeps the list, so that a resumed run goes on numbering.
struct SnapshotEntry {
    long index = 0;
    std::string label;  // "fill", "D=0.700", "peak", "end"
    double time = 0.0, relative_density = 0.0, upper_punch_pressure = 0.0;
};
std::string snapshot_vtu_name(long index);       // particles_NNNN.vtu
std::string snapshot_contacts_name(long index);  // contacts_NNNN.csv

// The curve's header: the columns first, in its order, then extras.
CsvTable make_curve_table();
void add_curve_row(CsvTable& table, const dem::CurveRow& row);

void write_contacts_csv(const std::string& path, const std::vector<dem::ContactRecord>& records);

// The run's results under the DESIGN 3.1 keys (initial_density, initial_coordination,
// neighbour_count, timing, energy) and more; `inputs` is echoed as given.
nlohmann::json dem_summary(const dem::DieRunInput& input, const dem::DieRunResult& result, const nlohmann::json& inputs,
                           int threads, double total_seconds);

}  // namespace granpress::io
