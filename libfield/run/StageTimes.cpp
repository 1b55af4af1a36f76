#include "run/StageTimes.hpp"

#include <cstdio>

namespace fieldkit {

void StageTimes::add(const char* name, double seconds) {
    for (auto& [n, s] : seconds_)
        if (n == name) {
            s += seconds;
            return;
        }
    seconds_.emplace_back(name, seconds);
}

std::string StageTimes::summary() const {
    double total = 0;
    for (const auto& stage : seconds_) total += stage.second;
    if (seconds_.empty() || !(total > 0)) return {};
    std::string line = "Stages:";
    char buffer[64];
    for (std::size_t i = 0; i < seconds_.size(); ++i) {
        std::snprintf(buffer, sizeof buffer, " %.1f %%", 100 * seconds_[i].second / total);
        line += (i ? ", " : " ") + seconds_[i].first + buffer;
    }
    std::snprintf(buffer, sizeof buffer, " of %.3g s in the steps", total);
    return line + buffer;
}

} // namespace fieldkit
