target_sources(field PRIVATE Case.cpp CommandLine.cpp Dictionary.cpp
                             TimeSelection.cpp)
