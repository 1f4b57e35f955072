flapsim_module(io SOURCES vtk.cpp csv.cpp output.cpp interrupt.cpp DEPS flapsim::core nlohmann_json::nlohmann_json)
