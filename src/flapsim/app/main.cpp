#include "flapsim/app/cli.hpp"

int main(int argc, char** argv) { return flapsim::app::main(argc, argv); }
