target_sources(field PRIVATE
  AtomicFile.cpp
  Csv.cpp
  FieldFile.cpp
  Hdf5.cpp
  Hdf5Attributes.cpp
  Hdf5Inspect.cpp
  ParticleFile.cpp
  Posix.cpp
  Temporaries.cpp
  TimeDirectories.cpp
  TimeDirectoryWriter.cpp
  TimeName.cpp
  WriteFault.cpp)
# Collective (MPI-IO) writers of the same files, for runs on several ranks (issue 8).
target_sources(field PRIVATE ParallelFieldFile.cpp ParallelHdf5.cpp ParallelParticleFile.cpp
                             ParallelTimeDirectory.cpp)
