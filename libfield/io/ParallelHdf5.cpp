#include "io/ParallelHdf5.hpp"

namespace fieldkit::io::h5 {

namespace {

// The MPI-IO file access of every parallel file: the serial files' v1.10 format (so readers see
// the same kind of file) and collective metadata writes (all ranks define the same objects in
// the same order).
Handle parallelFileAccess(const Context& ctx, const parallel::Communicator& comm) {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr); // errors become exceptions, as in Hdf5.cpp
    Handle fapl = checked(H5Pcreate(H5P_FILE_ACCESS), H5Pclose, ctx, "cannot create HDF5 fapl");
    checked(H5Pset_fapl_mpio(fapl.get(), comm.comm(), MPI_INFO_NULL), ctx,
            "cannot set the MPI-IO driver");
    checked(H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_V110), ctx,
            "cannot set HDF5 format bounds");
    checked(H5Pset_coll_metadata_write(fapl.get(), true), ctx, "cannot set collective metadata");
    return fapl;
}

} // namespace

Handle createParallelFile(const std::filesystem::path& path, const parallel::Communicator& comm) {
    const Context ctx{path.string(), false};
    Handle fapl = parallelFileAccess(ctx, comm);
    Handle fcpl = checked(H5Pcreate(H5P_FILE_CREATE), H5Pclose, ctx, "cannot create HDF5 fcpl");
    checked(H5Pset_obj_track_times(fcpl.get(), false), ctx, "cannot set HDF5 time tracking");
    return checked(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, fcpl.get(), fapl.get()), H5Fclose, ctx,
                   "cannot create HDF5 file (MPI-IO)");
}

Handle openParallelFileForWriting(const std::filesystem::path& path,
                                  const parallel::Communicator& comm) {
    const Context ctx{path.string(), false};
    Handle fapl = parallelFileAccess(ctx, comm);
    return checked(H5Fopen(path.c_str(), H5F_ACC_RDWR, fapl.get()), H5Fclose, ctx,
                   "cannot be opened for writing (MPI-IO)");
}

Handle collectiveTransfer(const Context& ctx) {
    Handle dxpl = checked(H5Pcreate(H5P_DATASET_XFER), H5Pclose, ctx, "cannot create HDF5 dxpl");
    checked(H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE), ctx,
            "cannot set collective transfers");
    return dxpl;
}

void writeCollective(hid_t dataset, const Context& ctx, const std::string& name, hid_t memType,
                     hid_t memSpace, hid_t fileSpace, const void* data) {
    const Handle dxpl = collectiveTransfer(ctx);
    checked(H5Dwrite(dataset, memType, memSpace, fileSpace, dxpl.get(), data), ctx,
            "dataset '" + name + "': cannot write (collective)");
}

} // namespace fieldkit::io::h5
