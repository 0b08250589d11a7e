#include "cli/app.hpp"

int main(int argc, char** argv) { return dynalist::cli::main(argc, argv); }
