target_sources(field PRIVATE CovectorStep.cpp Pse.cpp VicStep.cpp VortexDiagnostics.cpp
                             VortexSettings.cpp VortexTransfer.cpp)
