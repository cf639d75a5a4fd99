#include "fuzz_target.hpp"

#include "core/error.hpp"

#include <cstdlib>
#include <stdexcept>

namespace pendular::fuzz {

bool FuzzTarget::is_refusal(const std::exception& e) const {
    return dynamic_cast<const core::InputError*>(&e) != nullptr;
}

const std::filesystem::path& scratch_dir() {
    struct Scratch {
        std::filesystem::path path;
        Scratch() {
            std::string tmpl =
                (std::filesystem::temp_directory_path() / "pendular_fuzz.XXXXXX").string();
            if (!::mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a scratch folder");
            path = tmpl;
        }
        ~Scratch() {
            std::error_code ignored;
            std::filesystem::remove_all(path, ignored);
        }
    };
    static const Scratch scratch;
    return scratch.path;
}

} // namespace pendular::fuzz
