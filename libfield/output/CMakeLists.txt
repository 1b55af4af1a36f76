target_sources(field PRIVATE CsvTable.cpp DiagnosticsCsv.cpp Gnuplot.cpp GridDataset.cpp PvdIndex.cpp VtkFiles.cpp
                             XdmfIndex.cpp Xml.cpp)
