target_sources(field PRIVATE CsvTable.cpp Gnuplot.cpp GridDataset.cpp PvdIndex.cpp VtkFiles.cpp
                             XdmfIndex.cpp Xml.cpp)
