#pragma once
/// Parameters: the validated values of a list of FieldSpecs, read from TOML and --set.
#include "io/field_spec.hpp"

#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace pendular::io {

/// Validated parameter values. Construction gives the defaults; every setter validates
/// (type, range, choices) and throws InputError naming the key and the allowed range.
/// A spec whose key reads "NAME[].key" declares a key of the list NAME: TOML's array of
/// tables [[NAME]], each entry holding the keys it sets (no defaults: the reader of the list
/// decides what an omitted key means); errors name the entry, "NAME[2].key" (from 1).
class Parameters {
public:
    explicit Parameters(std::vector<FieldSpec> specs);

    /// Reads a TOML scenario file; unknown keys, wrong types and bad values are rejected.
    void load_file(const std::filesystem::path& path);
    /// Reads TOML text (same rules as load_file); `origin` names the source in errors.
    void load_string(const std::string& toml_text, const std::string& origin = "scenario");
    /// Applies "key=value" (value in TOML syntax; a bare word is taken as a string).
    void apply_set(const std::string& assignment);
    /// Sets one value with validation (integers are accepted for Real fields).
    void set(const std::string& key, FieldValue value);

    double real(const std::string& key) const;
    std::int64_t integer(const std::string& key) const;
    bool boolean(const std::string& key) const;
    const std::string& string(const std::string& key) const;
    const std::vector<double>& real_list(const std::string& key) const;
    /// A Table2 field: either a table or (if the user gave a name) empty.
    const Table2& table(const std::string& key) const;
    /// For a Table2 field that accepts names: the name given, or "" when a table was given.
    std::string table_name(const std::string& key) const;
    /// True if the user set the key explicitly (not the default).
    bool is_set(const std::string& key) const { return user_set_.count(key) > 0; }

    /// One entry of a list: the keys it sets ("kind", not "stage[].kind") and their values.
    using ListEntry = std::map<std::string, FieldValue>;
    /// The entries of list `name` (empty when the scenario gives none).
    const std::vector<ListEntry>& list(const std::string& name) const;
    /// Replaces list `name` with `entries`, each validated as a scenario's.
    void set_list(const std::string& name, const std::vector<ListEntry>& entries);

    /// The full resolved scenario as TOML (every key, grouped by table, with units as comments).
    std::string to_toml() const;
    /// The declarations.
    const std::vector<FieldSpec>& specs() const { return specs_; }

private:
    const FieldSpec& spec(const std::string& key) const;
    const FieldSpec& list_spec(const std::string& name, const std::string& key,
                               std::size_t entry) const;
    const FieldValue& value(const std::string& key) const;
    std::vector<FieldSpec> specs_;
    std::map<std::string, std::size_t> index_;
    std::map<std::string, FieldValue> values_;
    std::set<std::string> user_set_;
    std::map<std::string, std::vector<FieldSpec>> list_specs_; ///< list name -> its keys
    std::map<std::string, std::vector<ListEntry>> lists_;
};

} // namespace pendular::io
