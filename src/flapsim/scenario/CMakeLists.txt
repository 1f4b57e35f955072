flapsim_module(scenario SOURCES schema.cpp parse.cpp resolved.cpp registry.cpp
  DEPS flapsim::core flapsim::io tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json)
