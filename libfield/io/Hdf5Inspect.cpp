#include "io/Hdf5Inspect.hpp"

#include "io/Hdf5.hpp"

namespace fieldkit::io {

std::vector<StoredChunk> storedChunks(const std::filesystem::path& path, const std::string& name) {
    const h5::Context ctx{path.string(), true};
    h5::Handle file = h5::openFile(path);
    if (!h5::hasDataset(file.get(), ctx, name)) ctx.fail("no dataset '" + name + "'");
    h5::Handle dataset(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    if (dataset.get() < 0) ctx.fail("dataset '" + name + "': cannot open");
    h5::Handle space(H5Dget_space(dataset.get()), H5Sclose);
    hsize_t n = 0;
    if (H5Dget_num_chunks(dataset.get(), space.get(), &n) < 0)
        ctx.fail("dataset '" + name + "': not chunked");
    std::vector<StoredChunk> chunks;
    for (hsize_t c = 0; c < n; ++c) {
        haddr_t addr = 0;
        hsize_t size = 0;
        unsigned mask = 0;
        if (H5Dget_chunk_info(dataset.get(), space.get(), c, nullptr, &mask, &addr, &size) < 0)
            ctx.fail("dataset '" + name + "': cannot locate chunk " + std::to_string(c));
        chunks.push_back({addr, size});
    }
    return chunks;
}

} // namespace fieldkit::io
