target_sources(field PRIVATE
  AtomicFile.cpp
  Csv.cpp
  FieldFile.cpp
  FiniteCheck.cpp
  SolidFields.cpp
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
# The MPI-IO side of Hdf5.cpp, for the collective writes of FieldFile and ParticleFile.
target_sources(field PRIVATE ParallelHdf5.cpp)
