#pragma once
// −dE/dt from the energy history (METHODS §6: numerical dissipation shows as the gap between it
// and 2ν·enstrophy), the `dissipationFromEnergy` column of every solver's diagnostics.csv.
#include <filesystem>
#include <vector>

#include "parallel/Communicator.hpp"

namespace fieldkit {

// −dE/dt at the newest sample from the samples (t, E) so far: with samples n−2, n−1, n
// (h1 = t_n − t_{n−1}, h2 = t_{n−1} − t_{n−2}) the second-order one-sided difference
//   E'(t_n) ≈ E_n (2h1 + h2)/(h1 (h1 + h2)) − E_{n−1} (h1 + h2)/(h1 h2) + E_{n−2} h1/(h2 (h1 +
//   h2)),
// with two samples the first-order (E_n − E_{n−1})/h1, with one NaN.
class EnergyRate {
public:
    // Adds the sample (t, E) and returns −dE/dt at t.
    double add(double t, double E);
    // The last two samples as (t, E, t, E), oldest first, for a restart (empty, 2 or 4 values).
    std::vector<double> history() const;
    void restore(const std::vector<double>& history);
    // A restart's history from the diagnostics CSV (already truncated to the start time): the
    // last two rows' time and kineticEnergy, which the CSV holds to the last bit (%.17g), so
    // the rows after a restart are those of the uninterrupted run. Rank 0 reads, every rank
    // gets them (collective). A missing file or column leaves the history empty.
    void restoreFromCsv(const std::filesystem::path& csv, const parallel::Communicator& comm);

private:
    std::vector<double> t_, e_; // at most the last two samples
};

} // namespace fieldkit
