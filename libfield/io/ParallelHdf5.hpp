#pragma once
// Internal to libfield/io: the MPI-IO side of Hdf5.hpp. A file created collectively on a
// communicator with the serial files' format bounds and creation properties, and the
// collective transfer list every parallel read and write passes.
#include "io/Hdf5.hpp"
#include "parallel/Communicator.hpp"

namespace fieldkit::io::h5 {

// Collective H5Fcreate (truncating) with the MPI-IO driver on comm.
Handle createParallelFile(const std::filesystem::path& path, const parallel::Communicator& comm);
// Collective H5Fopen (read-write) of an existing file with the MPI-IO driver on comm.
Handle openParallelFileForWriting(const std::filesystem::path& path,
                                  const parallel::Communicator& comm);
// A transfer property list with H5FD_MPIO_COLLECTIVE (filters need collective transfers).
Handle collectiveTransfer(const Context& ctx);
// H5Dwrite with the collective list; a rank with nothing to write passes empty selections.
void writeCollective(hid_t dataset, const Context& ctx, const std::string& name, hid_t memType,
                     hid_t memSpace, hid_t fileSpace, const void* data);

} // namespace fieldkit::io::h5
