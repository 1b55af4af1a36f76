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
