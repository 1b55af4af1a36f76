target_sources(field PRIVATE DerivedFields.cpp FieldAverage.cpp ForceCoefficients.cpp FunctionObjects.cpp PointSampler.cpp
                             SampledFields.cpp)
