// runner_args.cpp - see runner_args.hpp.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include <unistd.h>

#include "runner_args.hpp"

namespace hil {

int parse_runner_args(int argc, char** argv, const char* prog, void (*usage)(std::FILE*), RunnerArgs& out,
                      const ExtraOption& extra) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        const std::function<std::string()> value = [&]() -> std::string {
            if (i + 1 >= argc) {
                std::fprintf(stderr, "%s: %s needs a value\n", prog, a.c_str());
                std::exit(2);
            }
            return argv[++i];
        };
        try {
            if (a == "--help" || a == "-h") {
                usage(stdout);
                return 0;
            } else if (a == "--scenario") out.scenario_path = value();
            else if (a == "--bus") out.bus = value();
            else if (a == "--seed") out.seed = std::stoull(value());
            else if (a == "--speed") out.speed = std::stod(value());
            else if (a == "--out") out.out_dir = value();
            else if (a == "--duration") out.duration_override = std::stod(value());
            else if (a == "--kill-fsw-at") out.kill_at = std::stod(value());
            else if (a == "--dead-ticks") out.dead_ticks = std::stoi(value());
            else if (a == "--tick-timeout-ms") out.tick_timeout_ms = std::stoi(value());
            else if (a == "--fsw") out.fsw_path = value();
            else if (a == "--no-spawn") out.spawn = false;
            else if (!extra || !extra(a, value)) {
                std::fprintf(stderr, "%s: unknown argument '%s' (see --help)\n", prog, a.c_str());
                return 2;
            }
        } catch (const std::exception&) {
            std::fprintf(stderr, "%s: bad value for %s\n", prog, a.c_str());
            return 2;
        }
    }
    if (out.scenario_path.empty()) {
        usage(stderr);
        return 2;
    }
    if (out.speed < 0.0) {
        std::fprintf(stderr, "%s: --speed must be >= 0\n", prog);
        return 2;
    }
    return -1;
}

std::string flight_binary(const RunnerArgs& args, const char* name) {
    if (!args.fsw_path.empty()) return args.fsw_path;
    char self[4096];
    const ssize_t n = ::readlink("/proc/self/exe", self, sizeof(self) - 1);
    std::string dir(self, n > 0 ? std::size_t(n) : 0);
    for (int up = 0; up < 2; ++up) {
        const auto s = dir.find_last_of('/');
        dir = s == std::string::npos ? "." : dir.substr(0, s);
    }
    return dir + "/fsw/" + name;
}

}  // namespace hil
