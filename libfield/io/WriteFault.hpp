#pragma once
// A test hook that makes a chosen write fail as if the disk were full, so tests can check that a
// failed write leaves no partial time directory and the earlier times intact.
//
// Every write of the io module passes one counting point, beforeWrite(): each atomicWriteFile,
// CSV header and CSV row; for an HDF5 file its header attributes (once), each dataset and each
// extra attribute; and each TimeDirectoryWriter::commit. injectWriteFailure(k) arms the hook: the
// k-th such write from then on throws RunError "<path>: No space left on device" (ENOSPC) instead
// of writing, and the hook disarms itself. k <= 0 disarms it. Without a call, the environment
// variable FIELDKIT_FAIL_WRITE=k (read once, at the first write) arms it the same way, which
// lets an integration test make a solver binary fail its k-th write.
//
// In an MPI run rank 0 alone counts (it makes every write a serial run makes: CSV rows, commits,
// and its part of each collective write), so FIELDKIT_FAIL_WRITE=k picks the same write on any
// number of ranks. A collective write passes beforeCollectiveWrite, where every rank throws the
// injected failure together, instead of rank 0 alone leaving the others in the collective call.
#include <filesystem>

#include "parallel/Communicator.hpp"

namespace fieldkit::io {

void injectWriteFailure(int k);

// The counting point: throws the injected failure for `target` when it is due.
void beforeWrite(const std::filesystem::path& target);
// The counting point of a collective write: all ranks call it; rank 0 counts, and a failure due
// is thrown as the same RunError on every rank.
void beforeCollectiveWrite(const std::filesystem::path& target, const parallel::Communicator& comm);

} // namespace fieldkit::io
