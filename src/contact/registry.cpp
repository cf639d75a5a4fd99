#include "contact/registry.hpp"

#include "contact/contact_pass.hpp"
#include "contact/linear_coulomb.hpp"
#include "core/error.hpp"

namespace pendular::contact {
using namespace pendular::core;

namespace {
struct ContactLawRow {
    const char* name;
    std::unique_ptr<ContactForcePass> (*make)(const ContactParams&);
};
template <class Law> std::unique_ptr<ContactForcePass> make(const ContactParams& p) {
    return std::make_unique<ContactPass<Law>>(p);
}
// The registry: one row per law.
const ContactLawRow contact_laws[] = {
    {"linear-coulomb", &make<LinearCoulomb>},
};
} // namespace

std::unique_ptr<ContactForcePass> make_contact_pass(const std::string& law,
                                                    const ContactParams& params) {
    for (const auto& row : contact_laws)
        if (law == row.name) return row.make(params);
    std::string names;
    for (const auto& row : contact_laws) names += std::string(names.empty() ? "" : ", ") + row.name;
    throw InputError("contact.law", "unknown law \"" + law + "\"; allowed: " + names);
}

std::vector<std::string> contact_law_names() {
    std::vector<std::string> out;
    for (const auto& row : contact_laws) out.emplace_back(row.name);
    return out;
}

} // namespace pendular::contact
