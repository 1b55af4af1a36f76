target_sources(field PRIVATE Case.cpp CommandLine.cpp Dictionary.cpp FunctionsDict.cpp
                             TimeSelection.cpp)
