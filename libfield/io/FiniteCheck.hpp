#pragma once
// The check every solver makes of the numbers it starts from: a dataset read from a file holds
// only finite values, else one InputError naming the file and the dataset, on every rank alike
// (each rank checks its part; the verdict is or-ed over the ranks).
#include <filesystem>
#include <span>
#include <string>

#include "core/Field.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::io {

void requireFinite(std::span<const double> values, const std::filesystem::path& file,
                   const std::string& dataset, const parallel::Communicator& comm);

inline void requireFinite(const Field<double>& f, const std::filesystem::path& file,
                          const std::string& dataset, const parallel::Communicator& comm) {
    requireFinite(std::span<const double>(f.data(), std::size_t(f.size())), file, dataset, comm);
}

} // namespace fieldkit::io
