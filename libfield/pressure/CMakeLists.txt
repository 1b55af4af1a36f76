# The pressure solves of METHODS §3a (issue 17): the operator on fluid, solid and air cells and
# its three solvers (FFTW's transforms, hypre's multigrid-preconditioned conjugate gradients).
target_sources(field PRIVATE FaceProjection.cpp MultigridPoisson.cpp PoissonSolver.cpp PressureDomain.cpp
                             ObstacleForce.cpp StaggeredFields.cpp
                             TransformPoisson.cpp)
