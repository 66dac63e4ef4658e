#include <iostream>

#include "cli.hpp"

int main(int argc, char** argv) { return soda::cli::run(argc, argv, std::cout, std::cerr); }
