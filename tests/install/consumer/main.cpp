// Solves an instance with the installed solver library and validates the plan with the
// installed validator: prints "optimal SOC valid".
#include <iostream>

#include <audit/validation.hpp>
#include <cbs/search.hpp>
#include <io/movingai.hpp>

int main(int argc, char** argv) {
    if (argc != 4) return 2;
    const hocbs::Instance inst = hocbs::read_instance(argv[1], argv[2], std::stoi(argv[3]));
    const hocbs::Result r = hocbs::solve(inst, *hocbs::config_from_name("WDG+hrct"));
    const mapfv::Report report = hocbs::validate_result(inst, r);
    std::cout << hocbs::to_string(r.status) << ' ' << r.soc << ' '
              << (report.valid() ? "valid" : "invalid") << '\n';
    return 0;
}
