// fcdeform: main() only hands the arguments to run() and returns its exit code.
#include <iostream>
#include <string>
#include <vector>

#include "app.h"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return fcd::cli::run(args, std::cout, std::cerr);
}
