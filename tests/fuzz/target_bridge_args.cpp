/// The `pendular bridge` arguments target: an input is the argument list that follows
/// `pendular bridge`, one argument per line, parsed and validated as the subcommand does
/// before it solves (parse_bridge_args). CLI11's ParseError is the CLI's own refusal (main
/// prints it and exits with its code), so it counts as one.
#include "bridge_args.hpp"
#include "fuzz_target.hpp"

namespace pendular::fuzz {

namespace {

class BridgeArgsTarget : public FuzzTarget {
public:
    std::string name() const override { return "bridge_args"; }

    void run(const std::string& input) override {
        std::vector<std::string> args;
        for (std::size_t start = 0; start < input.size();) {
            auto end = input.find('\n', start);
            if (end == std::string::npos) end = input.size();
            args.push_back(input.substr(start, end - start));
            start = end + 1;
        }
        try {
            cli::parse_bridge_args(args);
        } catch (const CLI::Success&) {
            // --help: the CLI prints the help and exits with 0.
        }
    }

    bool one_line_required(const std::exception& e) const override {
        return dynamic_cast<const CLI::ParseError*>(&e) == nullptr;
    }

    bool is_refusal(const std::exception& e) const override {
        return FuzzTarget::is_refusal(e) || dynamic_cast<const CLI::ParseError*>(&e) != nullptr;
    }
};

} // namespace

std::unique_ptr<FuzzTarget> make_bridge_args_target() {
    return std::make_unique<BridgeArgsTarget>();
}

} // namespace pendular::fuzz
