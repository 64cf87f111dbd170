// fcdeform: main() only hands the arguments to run() and returns its exit code.
#include <iostream>
#include <string>
#include <vector>

#include "app.h"
#include "signals.h"

int main(int argc, char** argv) {
  // The C++ streams need not follow C's stdio (nothing here prints through it); unsynced,
  // std::cin reads a mesh from a pipe in large blocks instead of a character at a time.
  std::ios::sync_with_stdio(false);
  fcd::cli::installBusHandler();
  std::vector<std::string> args(argv + 1, argv + argc);
  return fcd::cli::run(args, std::cout, std::cerr);
}
