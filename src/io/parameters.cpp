#include "io/parameters.hpp"

#include "core/error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

namespace pendular::io {
using namespace pendular::core;

namespace {

const char* type_name(FieldType t) {
    switch (t) {
    case FieldType::Real:
        return "a number";
    case FieldType::Integer:
        return "an integer";
    case FieldType::Boolean:
        return "a boolean";
    case FieldType::String:
        return "a string";
    case FieldType::RealList:
        return "a list of numbers";
    case FieldType::Table2:
        return "a table of [a, b] rows";
    }
    return "?";
}

/// Converts a TOML node to the value type the spec asks for, or throws.
FieldValue from_node(const FieldSpec& spec, const toml::node& node) {
    auto bad = [&]() -> InputError {
        return InputError(spec.key, fmt::format("expected {}; allowed: {}", type_name(spec.type),
                                                describe_range(spec)));
    };
    switch (spec.type) {
    case FieldType::Real:
        if (auto v = node.value_exact<double>()) return *v;
        if (auto v = node.value_exact<std::int64_t>()) return static_cast<double>(*v);
        throw bad();
    case FieldType::Integer:
        if (auto v = node.value_exact<std::int64_t>()) return *v;
        if (auto v = node.value_exact<double>(); v && std::floor(*v) == *v && std::abs(*v) < 9e15)
            return static_cast<std::int64_t>(*v);
        throw bad();
    case FieldType::Boolean:
        if (auto v = node.value_exact<bool>()) return *v;
        throw bad();
    case FieldType::String:
        if (auto v = node.value_exact<std::string>()) return *v;
        throw bad();
    case FieldType::RealList: {
        const auto* arr = node.as_array();
        if (!arr) throw bad();
        std::vector<double> out;
        for (const auto& e : *arr) {
            if (auto v = e.value<double>())
                out.push_back(*v);
            else
                throw bad();
        }
        return out;
    }
    case FieldType::Table2: {
        if (auto v = node.value_exact<std::string>()) return *v;
        const auto* arr = node.as_array();
        if (!arr) throw bad();
        Table2 out;
        for (const auto& row : *arr) {
            const auto* r = row.as_array();
            if (!r || r->size() != 2) throw bad();
            auto a = (*r)[0].value<double>();
            auto b = (*r)[1].value<double>();
            if (!a || !b) throw bad();
            out.push_back({*a, *b});
        }
        return out;
    }
    }
    throw bad();
}

void check_number(const FieldSpec& spec, double v) {
    const bool low = spec.min_exclusive ? !(v > spec.min) : !(v >= spec.min);
    if (!std::isfinite(v) || low || v > spec.max) {
        throw InputError(spec.key, fmt::format("value {} is outside the allowed range {}", v,
                                               describe_range(spec)));
    }
}

void validate(const FieldSpec& spec, const FieldValue& value) {
    switch (spec.type) {
    case FieldType::Real:
        check_number(spec, std::get<double>(value));
        break;
    case FieldType::Integer:
        check_number(spec, static_cast<double>(std::get<std::int64_t>(value)));
        break;
    case FieldType::RealList:
        for (double v : std::get<std::vector<double>>(value)) check_number(spec, v);
        break;
    case FieldType::String: {
        const auto& s = std::get<std::string>(value);
        if (!spec.choices.empty() &&
            std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end())
            throw InputError(spec.key, fmt::format("\"{}\" is not allowed; allowed: {}", s,
                                                   describe_range(spec)));
        break;
    }
    case FieldType::Table2:
        if (const auto* s = std::get_if<std::string>(&value)) {
            if (std::find(spec.choices.begin(), spec.choices.end(), *s) == spec.choices.end())
                throw InputError(spec.key, fmt::format("\"{}\" is not allowed; allowed: {}", *s,
                                                       describe_range(spec)));
        } else {
            for (const auto& row : std::get<Table2>(value))
                if (!std::isfinite(row[0]) || !std::isfinite(row[1]))
                    throw InputError(spec.key, "table entries must be finite numbers");
        }
        break;
    case FieldType::Boolean:
        break;
    }
}

void collect(const toml::table& table, const std::string& prefix,
             std::vector<std::pair<std::string, const toml::node*>>& out) {
    for (const auto& [k, v] : table) {
        std::string key =
            prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
        if (const auto* sub = v.as_table())
            collect(*sub, key, out);
        else
            out.emplace_back(key, &v);
    }
}

} // namespace

Parameters::Parameters(std::vector<FieldSpec> specs) : specs_(std::move(specs)) {
    for (std::size_t i = 0; i < specs_.size(); ++i) {
        const std::string& key = specs_[i].key;
        if (const auto at = key.find("[]."); at != std::string::npos) {
            list_specs_[key.substr(0, at)].push_back(specs_[i]);
            continue;
        }
        index_[key] = i;
        values_[key] = specs_[i].default_value;
    }
}

const FieldSpec& Parameters::list_spec(const std::string& name, const std::string& key,
                                       std::size_t entry) const {
    const auto& specs = list_specs_.at(name);
    for (const auto& s : specs)
        if (s.key == name + "[]." + key) return s;
    std::string known;
    for (const auto& s : specs)
        known += (known.empty() ? "" : ", ") + s.key.substr(name.size() + 3);
    throw InputError(fmt::format("{}[{}].{}", name, entry + 1, key),
                     fmt::format("unknown key; keys of [[{}]] are: {}", name, known));
}

const std::vector<Parameters::ListEntry>& Parameters::list(const std::string& name) const {
    if (!list_specs_.count(name)) throw InputError(name, "not a list of this scenario");
    static const std::vector<ListEntry> none;
    const auto it = lists_.find(name);
    return it == lists_.end() ? none : it->second;
}

void Parameters::set_list(const std::string& name, const std::vector<ListEntry>& entries) {
    if (!list_specs_.count(name)) throw InputError(name, "not a list of this scenario");
    std::vector<ListEntry> checked;
    for (std::size_t e = 0; e < entries.size(); ++e) {
        ListEntry out;
        for (const auto& [key, given] : entries[e]) {
            FieldSpec s = list_spec(name, key, e);
            s.key = fmt::format("{}[{}].{}", name, e + 1, key); // errors name the entry
            FieldValue value = given;
            if (s.type == FieldType::Real)
                if (const auto* i = std::get_if<std::int64_t>(&value))
                    value = static_cast<double>(*i);
            const bool type_ok =
                (s.type == FieldType::Real && std::holds_alternative<double>(value)) ||
                (s.type == FieldType::Integer && std::holds_alternative<std::int64_t>(value)) ||
                (s.type == FieldType::Boolean && std::holds_alternative<bool>(value)) ||
                (s.type == FieldType::String && std::holds_alternative<std::string>(value));
            if (!type_ok)
                throw InputError(s.key, fmt::format("expected {}; allowed: {}", type_name(s.type),
                                                    describe_range(s)));
            validate(s, value);
            out[key] = std::move(value);
        }
        checked.push_back(std::move(out));
    }
    lists_[name] = std::move(checked);
}

const FieldSpec& Parameters::spec(const std::string& key) const {
    auto it = index_.find(key);
    if (it == index_.end()) {
        // Suggest keys sharing the table prefix to help typos.
        std::string table = key.substr(0, key.find('.'));
        std::string known;
        for (const auto& s : specs_)
            if (s.key.rfind(table + ".", 0) == 0) known += (known.empty() ? "" : ", ") + s.key;
        throw InputError(key, "unknown key" + (known.empty()
                                                   ? std::string()
                                                   : "; keys of [" + table + "] are: " + known));
    }
    return specs_[it->second];
}

const FieldValue& Parameters::value(const std::string& key) const {
    spec(key);
    return values_.at(key);
}

void Parameters::set(const std::string& key, FieldValue value) {
    const FieldSpec& s = spec(key);
    if (s.type == FieldType::Real) {
        if (auto* i = std::get_if<std::int64_t>(&value)) value = static_cast<double>(*i);
    }
    bool type_ok = false;
    switch (s.type) {
    case FieldType::Real:
        type_ok = std::holds_alternative<double>(value);
        break;
    case FieldType::Integer:
        type_ok = std::holds_alternative<std::int64_t>(value);
        break;
    case FieldType::Boolean:
        type_ok = std::holds_alternative<bool>(value);
        break;
    case FieldType::String:
        type_ok = std::holds_alternative<std::string>(value);
        break;
    case FieldType::RealList:
        type_ok = std::holds_alternative<std::vector<double>>(value);
        break;
    case FieldType::Table2:
        type_ok =
            std::holds_alternative<Table2>(value) || std::holds_alternative<std::string>(value);
        break;
    }
    if (!type_ok)
        throw InputError(
            key, fmt::format("expected {}; allowed: {}", type_name(s.type), describe_range(s)));
    validate(s, value);
    values_[key] = std::move(value);
    user_set_.insert(key);
}

void Parameters::load_string(const std::string& text, const std::string& origin) {
    toml::table table;
    try {
        table = toml::parse(text, origin);
    } catch (const toml::parse_error& e) {
        throw InputError(origin, fmt::format("TOML syntax error at line {}, column {}: {}",
                                             e.source().begin.line, e.source().begin.column,
                                             e.description()));
    }
    // Lists first ([[stage]] tables), each replacing the list it names; then the keys.
    for (const auto& [k, v] : table) {
        const std::string name(k.str());
        if (!list_specs_.count(name)) continue;
        const auto* arr = v.as_array();
        if (!arr || (!arr->empty() && !arr->is_array_of_tables()))
            throw InputError(name, fmt::format("expected [[{}]] tables", name));
        std::vector<ListEntry> entries;
        for (std::size_t e = 0; e < arr->size(); ++e) {
            ListEntry entry;
            for (const auto& [sk, sv] : *(*arr)[e].as_table()) {
                FieldSpec s = list_spec(name, std::string(sk.str()), e);
                s.key = fmt::format("{}[{}].{}", name, e + 1, sk.str());
                entry[std::string(sk.str())] = from_node(s, sv);
            }
            entries.push_back(std::move(entry));
        }
        set_list(name, entries);
    }
    std::vector<std::pair<std::string, const toml::node*>> leaves;
    for (const auto& [k, v] : table) {
        const std::string key(k.str());
        if (list_specs_.count(key)) continue;
        if (const auto* sub = v.as_table())
            collect(*sub, key, leaves);
        else
            leaves.emplace_back(key, &v);
    }
    for (const auto& [key, node] : leaves) set(key, from_node(spec(key), *node));
}

void Parameters::load_file(const std::filesystem::path& path) {
    std::ifstream in(path);
    if (!in) throw InputError(path.string(), "cannot open scenario file");
    std::stringstream ss;
    ss << in.rdbuf();
    load_string(ss.str(), path.string());
}

void Parameters::apply_set(const std::string& assignment) {
    auto eq = assignment.find('=');
    if (eq == std::string::npos || eq == 0)
        throw InputError("--set", "expected key=value, got \"" + assignment + "\"");
    std::string key = assignment.substr(0, eq);
    std::string text = assignment.substr(eq + 1);
    if (const auto open = key.find('['); open != std::string::npos && open > 0) {
        // NAME[i].key: a key of an entry that the scenario gives (i from 1)
        const std::string name = key.substr(0, open);
        const auto close = key.find("].", open);
        if (!list_specs_.count(name) || close == std::string::npos)
            throw InputError(key, "unknown key");
        std::size_t entry = 0;
        try {
            entry = std::stoul(key.substr(open + 1, close - open - 1));
        } catch (const std::exception&) {
            throw InputError(key, fmt::format("expected {}[N].key with N from 1", name));
        }
        auto entries = list(name);
        if (entry < 1 || entry > entries.size())
            throw InputError(key, fmt::format("the scenario has {} [[{}]] tables: allowed N in "
                                              "[1, {}]",
                                              entries.size(), name, entries.size()));
        const std::string leaf = key.substr(close + 2);
        FieldSpec s = list_spec(name, leaf, entry - 1);
        s.key = key;
        toml::table t;
        try {
            t = toml::parse("v = " + text);
        } catch (const toml::parse_error&) {
            t = toml::table{{"v", text}};
        }
        entries[entry - 1][leaf] = from_node(s, *t.get("v"));
        set_list(name, entries);
        return;
    }
    const FieldSpec& s = spec(key);
    toml::table t;
    try {
        t = toml::parse("v = " + text);
    } catch (const toml::parse_error&) {
        t = toml::table{{"v", text}}; // a bare word: take it as a string
    }
    set(key, from_node(s, *t.get("v")));
}

double Parameters::real(const std::string& key) const {
    return std::get<double>(value(key));
}
std::int64_t Parameters::integer(const std::string& key) const {
    return std::get<std::int64_t>(value(key));
}
bool Parameters::boolean(const std::string& key) const {
    return std::get<bool>(value(key));
}
const std::string& Parameters::string(const std::string& key) const {
    return std::get<std::string>(value(key));
}
const std::vector<double>& Parameters::real_list(const std::string& key) const {
    return std::get<std::vector<double>>(value(key));
}
const Table2& Parameters::table(const std::string& key) const {
    static const Table2 empty;
    const auto& v = value(key);
    if (const auto* t = std::get_if<Table2>(&v)) return *t;
    return empty;
}
std::string Parameters::table_name(const std::string& key) const {
    const auto& v = value(key);
    if (const auto* s = std::get_if<std::string>(&v)) return *s;
    return "";
}

std::string Parameters::to_toml() const {
    // Group by table (everything before the last dot), in declaration order.
    std::vector<std::string> tables;
    std::map<std::string, std::vector<const FieldSpec*>> by_table;
    for (const auto& s : specs_) {
        if (s.key.find("[].") != std::string::npos) continue; // lists follow, as [[name]]
        auto dot = s.key.rfind('.');
        std::string t = dot == std::string::npos ? "" : s.key.substr(0, dot);
        if (!by_table.count(t)) tables.push_back(t);
        by_table[t].push_back(&s);
    }
    std::ostringstream out;
    out << "# Resolved scenario: every parameter, with the value used (defaults included).\n";
    for (const auto& t : tables) {
        if (!t.empty()) out << "\n[" << t << "]\n";
        for (const auto* s : by_table[t]) {
            auto dot = s->key.rfind('.');
            std::string leaf = dot == std::string::npos ? s->key : s->key.substr(dot + 1);
            out << leaf << " = " << to_toml_value(values_.at(s->key));
            if (!s->unit.empty() && s->unit != "-") out << "  # " << s->unit;
            out << "\n";
        }
    }
    for (const auto& [name, entries] : lists_)
        for (const auto& entry : entries) {
            out << "\n[[" << name << "]]\n";
            for (const auto& s : list_specs_.at(name)) { // in declaration order
                const std::string leaf = s.key.substr(name.size() + 3);
                const auto it = entry.find(leaf);
                if (it == entry.end()) continue;
                out << leaf << " = " << to_toml_value(it->second);
                if (!s.unit.empty() && s.unit != "-") out << "  # " << s.unit;
                out << "\n";
            }
        }
    return out.str();
}

} // namespace pendular::io
