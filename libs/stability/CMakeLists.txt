# docs/specification.md §8: the stability toolkit of [H] — pure (Eigen only).
add_library(landsim_stability src/polynomial.cpp src/hurwitz.cpp src/integral_square_error.cpp src/step_response.cpp)
target_include_directories(landsim_stability PUBLIC include)
target_link_libraries(landsim_stability PUBLIC Eigen3::Eigen)
