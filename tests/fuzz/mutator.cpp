#include "mutator.hpp"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <limits>

namespace pendular::fuzz {

namespace {

/// Numbers that parsers get wrong: zero, signs, the edges of double and of the integer types,
/// non-finite values and spellings TOML and strtod read differently.
const char* const interesting_numbers[] = {
    "0",
    "-0",
    "1",
    "-1",
    "2",
    "1e308",
    "-1e308",
    "1e-308",
    "4.9e-324",
    "1e999",
    "nan",
    "-nan",
    "inf",
    "-inf",
    "+inf",
    "NaN",
    "Infinity",
    "0.0",
    "1.5",
    "-1.5",
    "127",
    "128",
    "255",
    "256",
    "65535",
    "2147483647",
    "2147483648",
    "-2147483649",
    "4294967295",
    "4294967296",
    "9007199254740993",
    "9223372036854775807",
    "-9223372036854775808",
    "9223372036854775808",
    "18446744073709551615",
    "18446744073709551616",
    "99999999999999999999999",
    "1e15",
    "1e16",
    "0x7fffffff",
    "0o777",
    "0b101",
    "1_000",
    "1e",
    ".5",
    "5.",
    "00",
    "1e+",
    "+",
    "-",
    "",
};

/// Bytes that mean something to TOML, to the line readers or to C strings.
const char interesting_bytes[] = {'\0', '\n',   '\r',   '\t',   ' ', '"', '\'', '\\', '=', '[',
                                  ']',  '{',    '}',    ',',    '.', '#', '-',  '+',  'e', '0',
                                  '9',  '\x7f', '\x80', '\xff', '_', ':', 'n',  'i'};

std::vector<std::string> split_lines(const std::string& s) {
    std::vector<std::string> lines;
    std::size_t start = 0;
    while (start <= s.size()) {
        const auto end = s.find('\n', start);
        if (end == std::string::npos) {
            if (start < s.size()) lines.push_back(s.substr(start));
            break;
        }
        lines.push_back(s.substr(start, end - start));
        start = end + 1;
    }
    return lines;
}

std::string join_lines(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    return out;
}

bool numeric_char(char c) {
    return std::isdigit(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+' ||
           c == 'e' || c == 'E' || c == '_';
}

} // namespace

void Mutator::flip_bit(std::string& s) {
    if (s.empty()) return;
    s[below(s.size())] ^= static_cast<char>(1u << below(8));
}

void Mutator::set_byte(std::string& s) {
    if (s.empty()) return;
    s[below(s.size())] = chance(0.5) ? interesting_bytes[below(sizeof interesting_bytes)]
                                     : static_cast<char>(below(256));
}

void Mutator::insert_bytes(std::string& s) {
    const std::size_t n = 1 + below(8);
    std::string ins;
    for (std::size_t k = 0; k < n; ++k)
        ins += chance(0.6) ? interesting_bytes[below(sizeof interesting_bytes)]
                           : static_cast<char>(below(256));
    s.insert(below(s.size() + 1), ins);
}

void Mutator::delete_range(std::string& s) {
    if (s.empty()) return;
    const std::size_t at = below(s.size());
    s.erase(at, 1 + below(std::min<std::size_t>(32, s.size() - at)));
}

void Mutator::duplicate_range(std::string& s) {
    if (s.empty()) return;
    const std::size_t at = below(s.size());
    const std::string part = s.substr(at, 1 + below(std::min<std::size_t>(64, s.size() - at)));
    s.insert(below(s.size() + 1), part);
}

void Mutator::splice(std::string& s, const std::vector<std::string>& corpus) {
    if (corpus.empty()) return;
    const std::string& other = corpus[below(corpus.size())];
    // The head of one input, the tail of another: cut at lines most of the time, so that the
    // halves stay well-formed and the parser gets past its syntax checks.
    std::size_t cut_here = below(s.size() + 1), cut_there = below(other.size() + 1);
    if (chance(0.7)) {
        const auto a = s.find('\n', cut_here), b = other.find('\n', cut_there);
        cut_here = a == std::string::npos ? s.size() : a + 1;
        cut_there = b == std::string::npos ? other.size() : b + 1;
    }
    s = s.substr(0, cut_here) + other.substr(cut_there);
}

void Mutator::interesting_number(std::string& s) {
    // Collect the numeric tokens (runs of digits and number characters holding a digit).
    std::vector<std::pair<std::size_t, std::size_t>> numbers;
    for (std::size_t k = 0; k < s.size();) {
        if (!numeric_char(s[k])) {
            ++k;
            continue;
        }
        std::size_t end = k;
        bool digit = false;
        for (; end < s.size() && numeric_char(s[end]); ++end)
            if (std::isdigit(static_cast<unsigned char>(s[end]))) digit = true;
        if (digit) numbers.emplace_back(k, end - k);
        k = end;
    }
    const std::string value = interesting_numbers[below(std::size(interesting_numbers))];
    if (numbers.empty()) {
        s.insert(below(s.size() + 1), value);
        return;
    }
    const auto [at, len] = numbers[below(numbers.size())];
    s.replace(at, len, value);
}

void Mutator::swap_lines(std::string& s, const std::vector<std::string>& corpus) {
    auto lines = split_lines(s);
    if (lines.empty()) return;
    const std::size_t i = below(lines.size()), j = below(lines.size());
    auto value_of = [](const std::string& l) {
        const auto eq = l.find('=');
        return eq == std::string::npos ? std::string() : l.substr(eq + 1);
    };
    auto key_of = [](const std::string& l) {
        const auto eq = l.find('=');
        return eq == std::string::npos ? l : l.substr(0, eq);
    };
    switch (below(6)) {
    case 0: // another key's value (a number where a string goes, a list where a number goes)
        if (lines[i].find('=') != std::string::npos && lines[j].find('=') != std::string::npos)
            lines[i] = key_of(lines[i]) + "=" + value_of(lines[j]);
        break;
    case 1: // a value from another corpus item
        if (!corpus.empty()) {
            const auto other = split_lines(corpus[below(corpus.size())]);
            if (!other.empty() && lines[i].find('=') != std::string::npos) {
                const std::string v = value_of(other[below(other.size())]);
                if (!v.empty()) lines[i] = key_of(lines[i]) + "=" + v;
            }
        }
        break;
    case 2: // two lines trade places (a key moves to another [table])
        std::swap(lines[i], lines[j]);
        break;
    case 3: // a line twice (duplicate keys, repeated tables)
        lines.insert(lines.begin() + static_cast<long>(j), lines[i]);
        break;
    case 4: // a line gone
        lines.erase(lines.begin() + static_cast<long>(i));
        break;
    default: // a key under another key's name
        if (lines[i].find('=') != std::string::npos)
            lines[i] = key_of(lines[j]) + "=" + value_of(lines[i]);
        break;
    }
    s = join_lines(lines);
}

void Mutator::swap_tokens(std::string& s) {
    // Whitespace-separated tokens: two of them trade places.
    std::vector<std::pair<std::size_t, std::size_t>> tokens;
    for (std::size_t k = 0; k < s.size();) {
        if (std::isspace(static_cast<unsigned char>(s[k]))) {
            ++k;
            continue;
        }
        std::size_t end = k;
        while (end < s.size() && !std::isspace(static_cast<unsigned char>(s[end]))) ++end;
        tokens.emplace_back(k, end - k);
        k = end;
    }
    if (tokens.size() < 2) return;
    auto a = tokens[below(tokens.size())], b = tokens[below(tokens.size())];
    if (a.first > b.first) std::swap(a, b);
    if (a.first + a.second > b.first) return;
    const std::string ta = s.substr(a.first, a.second), tb = s.substr(b.first, b.second);
    s.replace(b.first, b.second, ta);
    s.replace(a.first, a.second, tb);
}

void Mutator::overwrite_word(std::string& s) {
    // A 1-, 4- or 8-byte field of a binary record: a count, a size, a flag or a double.
    static const std::uint64_t integers[] = {0,          1,          2,          0xff,
                                             0x7fffffff, 0x80000000, 0xffffffff, 1ull << 32,
                                             1ull << 40, 1ull << 62, ~0ull,      ~0ull - 1};
    static const double doubles[] = {0.0,
                                     -0.0,
                                     -1.0,
                                     1e308,
                                     -1e308,
                                     4.9e-324,
                                     std::numeric_limits<double>::quiet_NaN(),
                                     std::numeric_limits<double>::infinity(),
                                     -std::numeric_limits<double>::infinity()};
    char bytes[8];
    std::size_t width = 8;
    switch (below(4)) {
    case 0: {
        const std::uint64_t v = integers[below(std::size(integers))];
        std::memcpy(bytes, &v, 8);
        break;
    }
    case 1: {
        const double v = doubles[below(std::size(doubles))];
        std::memcpy(bytes, &v, 8);
        break;
    }
    case 2: {
        const auto v = static_cast<std::uint32_t>(integers[below(std::size(integers))]);
        std::memcpy(bytes, &v, 4);
        width = 4;
        break;
    }
    default:
        bytes[0] = static_cast<char>(below(4) == 0 ? 0xff : below(3));
        width = 1;
        break;
    }
    if (s.size() < width) return;
    std::memcpy(s.data() + below(s.size() - width + 1), bytes, width);
}

void Mutator::mutate_text_once(std::string& s, const std::vector<std::string>& corpus) {
    switch (below(11)) {
    case 0:
        flip_bit(s);
        break;
    case 1:
        set_byte(s);
        break;
    case 2:
        insert_bytes(s);
        break;
    case 3:
        delete_range(s);
        break;
    case 4:
        duplicate_range(s);
        break;
    case 5:
        splice(s, corpus);
        break;
    case 6:
    case 7:
        interesting_number(s);
        break;
    case 8:
    case 9:
        swap_lines(s, corpus);
        break;
    default:
        swap_tokens(s);
        break;
    }
    if (s.size() > max_size) s.resize(max_size);
}

std::string Mutator::mutate_text(const std::vector<std::string>& corpus) {
    std::string s = corpus.empty() ? std::string() : corpus[below(corpus.size())];
    const std::size_t n = 1 + below(4);
    for (std::size_t k = 0; k < n; ++k) mutate_text_once(s, corpus);
    return s;
}

std::string Mutator::mutate_binary(const std::string& item,
                                   const std::vector<std::string>& corpus) {
    std::string s = item;
    const std::size_t n = 1 + below(3);
    for (std::size_t k = 0; k < n; ++k) {
        switch (below(7)) {
        case 0:
            flip_bit(s);
            break;
        case 1:
            set_byte(s);
            break;
        case 2:
        case 3:
            overwrite_word(s);
            break;
        case 4:
            if (chance(0.5))
                delete_range(s);
            else
                insert_bytes(s);
            break;
        case 5:
            duplicate_range(s);
            break;
        default:
            if (!corpus.empty()) {
                // Splice at the same offset: the records line up, the values differ.
                const std::string& other = corpus[below(corpus.size())];
                const std::size_t cut = below(std::min(s.size(), other.size()) + 1);
                s = s.substr(0, cut) + other.substr(cut);
            }
            break;
        }
    }
    if (s.size() > max_size * 4) s.resize(max_size * 4);
    return s;
}

} // namespace pendular::fuzz
