// copy_case_parallel SRC DST NX NY NZ L: rewrites every time directory of the case SRC (cells
// NX NY NZ on the box [0, L)³) into DST through the parallel layer: each rank reads its slab of
// every fields.h5 dataset with the serial reader, all ranks write them collectively, particles
// are shared out in file order and written collectively, and each time directory is committed
// by rank 0. Run under mpirun; DST then holds what a run on that many ranks writes, for the
// utilities to read (tests/integration/mpi/utilities_read_parallel_output.sh).
#include <cstdio>
#include <filesystem>
#include <string>

#include "core/Error.hpp"
#include "core/Field.hpp"
#include "io/FieldFile.hpp"
#include "io/ParticleFile.hpp"
#include "io/TimeDirectories.hpp"
#include "io/TimeDirectoryWriter.hpp"
#include "parallel/MpiSession.hpp"
#include "parallel/SlabDecomposition.hpp"
#include "spectral/FftwMpi.hpp"

using namespace fieldkit;
namespace fs = std::filesystem;

namespace {

// One dataset from the slab reader to the collective writer, in its stored layout.
void copyDataset(const io::FieldFileReader& in, io::FieldFileWriter& out, const std::string& name,
                 const Grid& slab) {
    const io::DatasetInfo info = in.info(name);
    const Index3 n = slab.cells();
    const bool zyx = info.dims.size() >= 3 && info.dims[0] == std::uint64_t(n[2]) &&
                     info.dims[1] == std::uint64_t(n[1]) && info.dims[2] == std::uint64_t(n[0]);
    const bool componentMajor = !zyx && info.dims.size() == 4;
    const int components =
        info.dims.size() == 3 ? 1 : int(componentMajor ? info.dims[0] : info.dims[3]);
    using Class = io::DatasetInfo::Class;
    if (info.typeClass == Class::integer && info.elementSize == 1) {
        Field<std::uint8_t> f(slab, components);
        in.read(name, f);
        out.write(name, f);
    } else if (info.typeClass == Class::floating && info.elementSize == 4) {
        Field<float> f(slab, components);
        componentMajor ? in.readComponentMajor(name, f) : in.read(name, f);
        componentMajor ? out.writeComponentMajor(name, f) : out.write(name, f);
    } else {
        Field<double> f(slab, components);
        componentMajor ? in.readComponentMajor(name, f) : in.read(name, f);
        componentMajor ? out.writeComponentMajor(name, f) : out.write(name, f);
    }
}

// This rank's share of the particles, in file order (rank order in the rewritten file).
ParticleSet share(const ParticleSet& all, const parallel::Communicator& comm) {
    const std::size_t n = all.size(), r = std::size_t(comm.rank()), size = std::size_t(comm.size());
    const std::size_t begin = n * r / size, end = n * (r + 1) / size;
    ParticleSet mine;
    if (all.hasAffine()) mine.enableAffine();
    if (all.hasCirculation()) mine.enableCirculation();
    mine.resize(end - begin);
    for (std::size_t p = begin; p < end; ++p) {
        for (int a = 0; a < 3; ++a) {
            mine.x[a][p - begin] = all.x[a][p];
            mine.v[a][p - begin] = all.v[a][p];
            if (all.hasCirculation()) mine.alpha[a][p - begin] = all.alpha[a][p];
        }
        for (int q = 0; all.hasAffine() && q < 9; ++q) mine.C[q][p - begin] = all.C[q][p];
        mine.mass[p - begin] = all.mass[p];
    }
    return mine;
}

} // namespace

int main(int argc, char** argv) {
    parallel::MpiSession session(argc, argv, true);
    const fftw::MpiSession fftwMpi(session.communicator());
    const auto& comm = session.communicator();
    if (argc != 7) {
        if (comm.isRoot()) std::fprintf(stderr, "usage: copy_case_parallel SRC DST NX NY NZ L\n");
        return 2;
    }
    try {
        const fs::path src = argv[1], dst = argv[2];
        const double L = std::stod(argv[6]);
        const Grid grid({std::stoi(argv[3]), std::stoi(argv[4]), std::stoi(argv[5])}, Vec3::Zero(),
                        Vec3(L, L, L));
        const parallel::SlabDecomposition slabs(grid, comm);
        if (comm.isRoot()) {
            fs::create_directories(dst);
            for (const char* dir : {"system", "constant"})
                fs::copy(src / dir, dst / dir, fs::copy_options::recursive);
        }
        comm.barrier();
        for (const io::TimeEntry& time : io::listTimes(src)) {
            io::TimeDirectoryWriter out(dst, time.value, 6, comm);
            const io::FieldFileReader reader(time.path / "fields.h5", grid);
            {
                io::FieldFileWriter writer(out.path() / "fields.h5", slabs.localGrid(),
                                           reader.meta(), comm);
                for (const std::string& name : reader.datasets())
                    copyDataset(reader, writer, name, slabs.localGrid());
                writer.close();
            }
            if (fs::exists(time.path / "particles.h5")) {
                io::FileMeta meta;
                const ParticleSet all = io::readParticles(time.path / "particles.h5", grid, meta);
                io::writeParticles(out.path() / "particles.h5", grid, meta, share(all, comm), comm);
            }
            out.commit();
            if (out.name() != time.name)
                throw RunError("time " + time.name + " was rewritten as " + out.name());
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "rank %d: %s\n", comm.rank(), e.what());
        session.abort(1);
    }
    return 0;
}
