#pragma once
/// Registry of contact laws: a new law is one header plus one row in registry.cpp.
#include "contact/contact_force_pass.hpp"

#include <memory>
#include <string>
#include <vector>

namespace pendular::contact {

/// Builds the contact pass of the named law; InputError naming `contact.law` if unknown.
std::unique_ptr<ContactForcePass> make_contact_pass(const std::string& law,
                                                    const ContactParams& params);
/// Names of the registered contact laws.
std::vector<std::string> contact_law_names();

} // namespace pendular::contact
