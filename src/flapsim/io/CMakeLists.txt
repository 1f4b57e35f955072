find_package(ZLIB REQUIRED)  # CRC-32 of the checkpoint files
flapsim_module(io SOURCES vtk.cpp csv.cpp output.cpp interrupt.cpp checkpoint.cpp
  DEPS flapsim::core nlohmann_json::nlohmann_json ZLIB::ZLIB)
