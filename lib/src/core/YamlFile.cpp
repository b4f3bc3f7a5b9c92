#include <rbpf/core/Errors.h>
#include <rbpf/core/YamlFile.h>

#include <mrpt/containers/yaml.h>

#include <libfyaml.h>

#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>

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

// MRPT's reader stops at the first syntax error and keeps what it had read, so an unclosed
// bracket would drop the rest of the file without a word and a repeated key would silently win.
// libfyaml's document builder reads the whole text first and reports where it went wrong.
std::optional<std::string> syntaxError(const std::string& text) {
    std::string report;
    fy_diag_cfg diag_cfg;
    fy_diag_cfg_default(&diag_cfg);
    diag_cfg.fp = nullptr;
    diag_cfg.output_fn = appendReport;
    diag_cfg.user = &report;
    diag_cfg.colorize = false;
    const std::unique_ptr<fy_diag, void (*)(fy_diag*)> diag(fy_diag_create(&diag_cfg),
                                                            fy_diag_destroy);
    if (!diag) return std::nullopt;  // out of memory: MRPT's reader still checks what it can
    fy_parse_cfg parse_cfg{};
    parse_cfg.flags = FYPCF_QUIET;
    parse_cfg.diag = diag.get();
    fy_document* doc = fy_document_build_from_string(&parse_cfg, text.data(), text.size());
    if (doc) {
        fy_document_destroy(doc);
        return std::nullopt;
    }
    // An empty file, or one of comments only, holds no document and is no error: libfyaml
    // builds nothing and reports no error line; MRPT's reader gives it a null node.
    const std::size_t tag_at = report.find(kErrorTag);
    if (tag_at == std::string::npos) return std::nullopt;
    return locateReport(report, tag_at);
}

}  // namespace

mrpt::containers::yaml readYamlFile(const std::string& path, const std::string& what,
                                    bool is_data) {
    std::ifstream in(path);
    if (!in) throw IoError(path + ": cannot open " + what);
    std::stringstream text;
    text << in.rdbuf();
    if (const auto error = syntaxError(text.str())) {
        const std::string message = path + *error;
        if (is_data) throw IoError(message);
        throw ConfigError(message);
    }
    try {
        return mrpt::containers::yaml::FromText(text.str());
    } catch (const std::exception& e) {
        const std::string message = path + ": not valid YAML: " + mrptMessage(e.what());
        if (is_data) throw IoError(message);
        throw ConfigError(message);
    }
}

}  // namespace rbpf
