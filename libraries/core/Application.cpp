#include "core/Application.hpp"

#include <iostream>
#include <omp.h>

#include "core/InputError.hpp"

namespace softgrain::core {

std::string version() { return SOFTGRAIN_VERSION; }

int runApplication(int argc, const char* const* argv, const AppInfo& info, const std::function<int(const ArgList&)>& body)
{
    try {
        const ArgList args(argc, argv, info);
        if (args.helpRequested()) {
            std::cout << args.usage();
            return 0;
        }
        std::error_code ec;
        const auto casePath = std::filesystem::absolute(args.casePath(), ec);
        std::cout << info.name << " (softgrain " << version() << ")\n"
                  << "  case    : " << casePath.string() << '\n'
                  << "  threads : " << omp_get_max_threads() << " (OpenMP)\n\n";
        return body(args);
    } catch (const InputError& e) {
        std::cerr << "\n--> " << info.name << ": FATAL INPUT ERROR\n    " << e.what() << "\n\n";
        return 1;
    } catch (const std::exception& e) {
        std::cerr << "\n--> " << info.name << ": FATAL ERROR\n    " << e.what() << "\n\n";
        return 2;
    }
}

} // namespace softgrain::core
