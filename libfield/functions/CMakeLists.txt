target_sources(field PRIVATE DerivedFields.cpp FunctionObjects.cpp PointSampler.cpp
                             SampledFields.cpp)
