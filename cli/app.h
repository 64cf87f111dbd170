// The command line: parses arguments into options structs, calls the library and turns its
// one error type into a message on |err| and an exit code. Tests call run() in-process.
#pragma once

#include <iostream>
#include <string>
#include <vector>

namespace fcd::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err,
        std::istream& in = std::cin);

}  // namespace fcd::cli
