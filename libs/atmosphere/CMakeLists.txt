add_library(landsim_atmosphere src/dryden.cpp src/dryden_modes_baseline.cpp src/dryden_modes_avx2.cpp src/wind_field.cpp)
target_include_directories(landsim_atmosphere PUBLIC include)
target_link_libraries(landsim_atmosphere PUBLIC landsim_core)
# The Dryden mode sum once more with AVX2, chosen at run time by the CPU (src/dryden_modes.hpp): no -mfma, so that
# both builds give the same bits.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set_source_files_properties(src/dryden_modes_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mno-fma")
endif()
