#include "diagnostics/EnergyRate.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

namespace fieldkit {

double EnergyRate::add(double t, double E) {
    double rate = std::numeric_limits<double>::quiet_NaN();
    if (t_.size() == 2) {
        const double h1 = t - t_[1], h2 = t_[1] - t_[0];
        rate = -(E * (2 * h1 + h2) / (h1 * (h1 + h2)) - e_[1] * (h1 + h2) / (h1 * h2) +
                 e_[0] * h1 / (h2 * (h1 + h2)));
    } else if (t_.size() == 1) {
        rate = -(E - e_[0]) / (t - t_[0]);
    }
    t_.push_back(t);
    e_.push_back(E);
    if (t_.size() > 2) {
        t_.erase(t_.begin());
        e_.erase(e_.begin());
    }
    return rate;
}

std::vector<double> EnergyRate::history() const {
    std::vector<double> h;
    for (std::size_t n = 0; n < t_.size(); ++n) {
        h.push_back(t_[n]);
        h.push_back(e_[n]);
    }
    return h;
}

void EnergyRate::restore(const std::vector<double>& history) {
    t_.clear();
    e_.clear();
    for (std::size_t n = 0; n + 1 < history.size(); n += 2) {
        t_.push_back(history[n]);
        e_.push_back(history[n + 1]);
    }
}

void EnergyRate::restoreFromCsv(const std::filesystem::path& csv,
                                const parallel::Communicator& comm) {
    std::string packed; // "t E t E" of the last two rows, on rank 0
    if (comm.isRoot()) {
        std::ifstream in(csv);
        std::string line;
        int column = -1;
        std::vector<std::pair<std::string, std::string>> rows;
        while (std::getline(in, line)) {
            if (line.empty() || line[0] == '#') continue;
            std::vector<std::string> cells;
            std::stringstream fields(line);
            for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
            if (column < 0) { // the header
                for (std::size_t c = 0; c < cells.size(); ++c)
                    if (cells[c] == "kineticEnergy") column = int(c);
                if (column < 0) break;
                continue;
            }
            if (int(cells.size()) > column) rows.emplace_back(cells[0], cells[std::size_t(column)]);
        }
        for (std::size_t r = rows.size() > 2 ? rows.size() - 2 : 0; r < rows.size(); ++r)
            packed += rows[r].first + " " + rows[r].second + " ";
    }
    comm.broadcast(packed);
    std::vector<double> history;
    std::istringstream values(packed);
    for (std::string v; values >> v;) history.push_back(std::stod(v));
    restore(history);
}

} // namespace fieldkit
