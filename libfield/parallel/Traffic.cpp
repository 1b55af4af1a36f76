#include "parallel/Traffic.hpp"

#include <atomic>

namespace fieldkit::parallel {

namespace {
std::array<std::atomic<std::uint64_t>, trafficKinds> sent{};
}

void countSent(Traffic kind, std::uint64_t bytes) {
    sent[std::size_t(kind)].fetch_add(bytes, std::memory_order_relaxed);
}

std::array<std::uint64_t, trafficKinds> bytesSent() {
    std::array<std::uint64_t, trafficKinds> totals{};
    for (std::size_t k = 0; k < totals.size(); ++k) totals[k] = sent[k].load();
    return totals;
}

} // namespace fieldkit::parallel
