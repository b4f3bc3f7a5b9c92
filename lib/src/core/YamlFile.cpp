#include <rbpf/core/ConfigValue.h>
#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>

#include <mrpt/containers/yaml.h>

#include <libfyaml.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>
#include <unordered_map>

namespace rbpf {

namespace {

void appendReport(fy_diag*, void* user, const char* text, std::size_t length) {
    static_cast<std::string*>(user)->append(text, length);
}

constexpr std::string_view kErrorTag = ": error: ";

// What follows the file name in the message: ":<line>: not valid YAML: <message> (column <c>)"
// from the report line holding kErrorTag at `tag_at`, "<source>:<line>:<column>: error:
// <message>", or that whole line if its source part reads otherwise.
std::string locateReport(const std::string& report, std::size_t tag_at) {
    const std::size_t begin = report.rfind('\n', tag_at);
    const std::size_t from = begin == std::string::npos ? 0 : begin + 1;
    const std::size_t eol = report.find('\n', tag_at);  // npos - x still reaches the end
    const std::string where = report.substr(from, tag_at - from);
    const std::size_t col_at = where.rfind(':');
    const std::size_t line_at = col_at == std::string::npos || col_at == 0
                                    ? std::string::npos
                                    : where.rfind(':', col_at - 1);
    if (line_at == std::string::npos) return ": not valid YAML: " + report.substr(from, eol - from);
    const std::size_t message_at = tag_at + kErrorTag.size();
    return ":" + where.substr(line_at + 1, col_at - line_at - 1) +
           ": not valid YAML: " + report.substr(message_at, eol - message_at) + " (column " +
           where.substr(col_at + 1) + ")";
}

using Node = mrpt::containers::yaml::node_t;

/// The node tree MRPT's yaml class holds, built from libfyaml's: mappings and sequences as
/// they are, every scalar as its text (core/ConfigValue.h converts it by key), a plain empty,
/// "~" or "null" scalar as a null node. Anchors and aliases are resolved before (libfyaml
/// refuses documents nested more than 64 deep, so the recursion is bounded).
Node toNode(fy_node* node) {
    Node out;
    if (!node) return out;
    switch (fy_node_get_type(node)) {
        case FYNT_SCALAR: {
            std::size_t length = 0;
            const char* text = fy_node_get_scalar(node, &length);
            const std::string value(text ? text : "", text ? length : 0);
            const bool plain = fy_node_get_style(node) == FYNS_PLAIN;
            if (plain && (value.empty() || value == "~" || value == "null" || value == "Null" ||
                          value == "NULL"))
                return out;
            out.d.emplace<mrpt::containers::yaml::scalar_t>().emplace<std::string>(value);
            return out;
        }
        case FYNT_SEQUENCE: {
            auto& items = out.d.emplace<mrpt::containers::yaml::sequence_t>();
            void* at = nullptr;
            while (fy_node* item = fy_node_sequence_iterate(node, &at))
                items.push_back(toNode(item));
            return out;
        }
        case FYNT_MAPPING: {
            auto& entries = out.d.emplace<mrpt::containers::yaml::map_t>();
            void* at = nullptr;
            while (fy_node_pair* pair = fy_node_mapping_iterate(node, &at)) {
                fy_node* key = fy_node_pair_key(pair);
                if (!key || fy_node_get_type(key) != FYNT_SCALAR) {
                    const std::unique_ptr<char, void (*)(void*)> where(fy_node_get_path(node),
                                                                       std::free);
                    throw std::runtime_error(
                        ": not valid YAML: " + std::string(where ? where.get() : "/") +
                        ": a key must be a scalar");
                }
                std::size_t length = 0;
                const char* text = fy_node_get_scalar(key, &length);
                entries[Node(std::string(text ? text : "", text ? length : 0))] =
                    toNode(fy_node_pair_value(pair));
            }
            return out;
        }
    }
    return out;
}

/// Nodes the document holds once its aliases are expanded, counted without expanding them (each
/// anchored node's count once): an alias of an alias of ... (ten lines of ten aliases each)
/// expands to 10^10 nodes, which resolving would try to build. Stops counting past `limit`.
std::size_t expandedNodes(fy_node* node, std::unordered_map<fy_node*, std::size_t>& counted,
                          std::size_t limit) {
    if (!node) return 0;
    if (fy_node_is_alias(node)) node = fy_node_resolve_alias(node);
    if (!node) return 0;
    if (const auto it = counted.find(node); it != counted.end()) return it->second;
    counted[node] = limit + 1;  // an alias back into itself: too many
    std::size_t n = 1;
    void* at = nullptr;
    if (fy_node_get_type(node) == FYNT_SEQUENCE) {
        while (fy_node* item = fy_node_sequence_iterate(node, &at))
            if ((n += expandedNodes(item, counted, limit)) > limit) break;
    } else if (fy_node_get_type(node) == FYNT_MAPPING) {
        while (fy_node_pair* pair = fy_node_mapping_iterate(node, &at)) {
            n += expandedNodes(fy_node_pair_key(pair), counted, limit);
            n += expandedNodes(fy_node_pair_value(pair), counted, limit);
            if (n > limit) break;
        }
    }
    counted[node] = std::min(n, limit + 1);
    return counted[node];
}

/// The document of a YAML text, or why it is not valid YAML (":<line>: not valid YAML: ...",
/// to follow the file name).
//
// MRPT's own reader stops at the first syntax error and keeps what it had read, so an unclosed
// bracket would drop the rest of the file without a word and a repeated key would silently win;
// it also fails on valid YAML (anchors and aliases, keys without values) with an assertion, and
// leaks its parser when it throws. libfyaml's document builder reads the whole text, reports
// where it went wrong, and resolves anchors, aliases and merge keys; the tree is then handed
// to MRPT's yaml class as it is.
struct Parsed {
    Node root;
    std::optional<std::string> error;
};

Parsed parse(const std::string& text) {
    // YAML is UTF-8 text with no control characters but tab and line breaks; libfyaml passes
    // some of either through.
    std::size_t line_begin = 0;
    for (std::size_t line = 1; line_begin < text.size(); ++line) {
        std::size_t line_end = text.find('\n', line_begin);
        if (line_end == std::string::npos) line_end = text.size();
        const std::string row = text.substr(line_begin, line_end - line_begin);
        for (std::size_t k = 0; k < row.size(); ++k) {
            const auto u = static_cast<unsigned char>(row[k]);
            if ((u < 0x20 && row[k] != '\t' && row[k] != '\r') || u == 0x7F) {
                char code[8];
                std::snprintf(code, sizeof code, "0x%02X", u);
                return {{},
                        ":" + std::to_string(line) + ": not valid YAML: control character " + code +
                            " (column " + std::to_string(k + 1) + ")"};
            }
        }
        if (!config::isUtf8(row))
            return {{}, ":" + std::to_string(line) + ": not valid YAML: not UTF-8 text"};
        line_begin = line_end + 1;
    }
    std::string report;
    fy_diag_cfg diag_cfg;
    fy_diag_cfg_default(&diag_cfg);
    diag_cfg.fp = nullptr;
    diag_cfg.output_fn = appendReport;
    diag_cfg.user = &report;
    diag_cfg.colorize = false;
    const std::unique_ptr<fy_diag, void (*)(fy_diag*)> diag(fy_diag_create(&diag_cfg),
                                                            fy_diag_destroy);
    if (!diag) throw std::bad_alloc();
    fy_parse_cfg parse_cfg{};
    parse_cfg.flags = FYPCF_QUIET;
    parse_cfg.diag = diag.get();
    const std::unique_ptr<fy_document, void (*)(fy_document*)> doc(
        fy_document_build_from_string(&parse_cfg, text.data(), text.size()), fy_document_destroy);
    const std::size_t tag_at = report.find(kErrorTag);
    // An empty file, or one of comments only, holds no document and is no error: libfyaml
    // builds nothing and reports no error line; it is a null node.
    if (!doc)
        return {{},
                tag_at == std::string::npos ? std::nullopt
                                            : std::optional(locateReport(report, tag_at))};
    // No configuration holds more than a few hundred values.
    constexpr std::size_t kMaxNodes = 100000;
    std::unordered_map<fy_node*, std::size_t> counted;
    if (expandedNodes(fy_document_root(doc.get()), counted, kMaxNodes) > kMaxNodes)
        return {{},
                ": not valid YAML for a configuration: its aliases expand to more than " +
                    std::to_string(kMaxNodes) + " values"};
    if (fy_document_resolve(doc.get()) != 0) {
        const std::size_t resolve_tag = report.find(kErrorTag);
        return {{},
                resolve_tag == std::string::npos
                    ? std::string(": not valid YAML: an alias names no anchor")
                    : locateReport(report, resolve_tag)};
    }
    try {
        return {toNode(fy_document_root(doc.get())), std::nullopt};
    } catch (const std::runtime_error& e) {
        return {{}, std::string(e.what())};
    }
}

}  // namespace

mrpt::containers::yaml readYamlFile(const std::string& path, const std::string& what,
                                    bool is_data) {
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot open " + what);
    std::stringstream text;
    text << in.rdbuf();
    return parseYamlText(text.str(), path, is_data);
}

mrpt::containers::yaml parseYamlText(const std::string& text, const std::string& name,
                                     bool is_data) {
    Parsed parsed = parse(text);
    if (parsed.error) {
        const std::string message = name + *parsed.error;
        if (is_data) throw IoError(message);
        throw ConfigError(message);
    }
    return mrpt::containers::yaml(parsed.root);
}

}  // namespace rbpf
