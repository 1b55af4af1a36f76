target_sources(field PRIVATE XdmfIndex.cpp)
