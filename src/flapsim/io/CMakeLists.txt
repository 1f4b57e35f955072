flapsim_module(io SOURCES vtk.cpp csv.cpp output.cpp DEPS flapsim::core nlohmann_json::nlohmann_json)
