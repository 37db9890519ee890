#include "app.hpp"

int main(int argc, char** argv) { return aeroframe::cli::run(argc, argv); }
