# Initial conditions and regions for setFields (METHODS §7).
target_sources(field PRIVATE AnalyticFlows.cpp InitialCondition.cpp PoissonPressure.cpp
                             RandomSolenoidal.cpp Regions.cpp SetFieldsDict.cpp StartState.cpp SurfaceMesh.cpp
                             VortexRings.cpp)
