# docs/specification.md §11–§12: Rosenbrock's minimiser, the direct optimal-control problem of the glideslope capture
# (gradient method with terminal constraints, CVODES forward/adjoint) — pure (Eigen, SUNDIALS, the airframe).
add_library(landsim_optim src/rosenbrock.cpp src/criterion.cpp src/control_grid.cpp src/capture.cpp
                          src/gradient_method.cpp src/inverse.cpp src/identifiability.cpp)
target_include_directories(landsim_optim PUBLIC include)
target_link_libraries(landsim_optim PUBLIC landsim_airframe landsim_nav Eigen3::Eigen
                                    PRIVATE SUNDIALS::cvodes SUNDIALS::nvecserial)
