#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) { return vesselsim::app::RunCli(argc, argv, std::cout, std::cerr); }
