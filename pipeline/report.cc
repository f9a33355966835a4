// report.md / report.html: the stage list with links to every output file,
// and each stage's summary (Markdown as it is in report.md, rendered to HTML
// by cmark-gfm in report.html).
#include "pipeline/report.h"

#include <cmark-gfm-core-extensions.h>
#include <cmark-gfm.h>
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "pipeline/provenance.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSummaryFile = "summary.md";

std::vector<std::string> FilesOf(const std::string& run_dir, const std::string& output_dir) {
  std::vector<std::string> files;
  std::error_code ec;
  if (!fs::is_directory(output_dir, ec)) return files;
  for (const auto& entry : fs::recursive_directory_iterator(output_dir, ec)) {
    if (entry.is_regular_file())
      files.push_back(fs::relative(entry.path(), run_dir).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

bool IsPicture(const std::string& file) {
  return file.size() > 4 && file.compare(file.size() - 4, 4, ".png") == 0;
}

std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// cmark-gfm keeps its syntax extensions in one process-wide registry, which
// cmark_gfm_core_extensions_ensure_registered fills without a lock: once.
void RegisterMarkdownExtensions() {
  static std::once_flag once;
  std::call_once(once, [] { cmark_gfm_core_extensions_ensure_registered(); });
}

// A stage's summary.md as HTML: GitHub-flavoured Markdown with its tables,
// rendered in cmark's safe mode (raw HTML becomes a comment, javascript: and
// other unsafe links lose their target; invalid UTF-8 becomes U+FFFD), its
// headings two levels down (at most <h6>) so that they sit under the stage's
// <h2>.
std::string SummaryHtml(const std::string& markdown) {
  RegisterMarkdownExtensions();
  constexpr int kOptions = CMARK_OPT_VALIDATE_UTF8;  // and not CMARK_OPT_UNSAFE
  const std::unique_ptr<cmark_parser, decltype(&cmark_parser_free)> parser(
      cmark_parser_new(kOptions), &cmark_parser_free);
  cmark_syntax_extension* table = cmark_find_syntax_extension("table");
  ACTSEE_DEMAND(parser != nullptr && table != nullptr &&
                    cmark_parser_attach_syntax_extension(parser.get(), table) != 0,
                "cmark-gfm: no parser with the table extension");
  cmark_parser_feed(parser.get(), markdown.data(), markdown.size());
  const std::unique_ptr<cmark_node, decltype(&cmark_node_free)> document(
      cmark_parser_finish(parser.get()), &cmark_node_free);
  cmark_iter* it = cmark_iter_new(document.get());
  for (cmark_event_type event; (event = cmark_iter_next(it)) != CMARK_EVENT_DONE;) {
    cmark_node* node = cmark_iter_get_node(it);
    if (event == CMARK_EVENT_ENTER && cmark_node_get_type(node) == CMARK_NODE_HEADING) {
      cmark_node_set_heading_level(node, std::min(6, cmark_node_get_heading_level(node) + 2));
    }
  }
  cmark_iter_free(it);
  char* html =
      cmark_render_html(document.get(), kOptions, cmark_parser_get_syntax_extensions(parser.get()));
  const std::string out(html);
  cmark_get_default_mem_allocator()->free(html);
  return out;
}

std::string Status(const StageReport& s) {
  if (s.ran) return fmt::format("ran in {:.1f} s ({})", s.seconds, s.reason);
  return fmt::format("up to date (made in {:.1f} s)", s.recorded_seconds);
}

}  // namespace

std::string ReportMarkdown(const std::string& run_dir, const ReportInfo& info,
                           const std::vector<StageReport>& stages) {
  std::ostringstream md;
  md << "# " << info.title << "\n\n";
  for (const std::string& line : info.notes) md << line << "  \n";
  md << "\n| stage | status | output |\n|---|---|---|\n";
  for (const StageReport& s : stages) {
    const std::string rel = fs::relative(s.output_dir, run_dir).generic_string();
    md << "| " << s.name << " | " << Status(s) << " | [" << rel << "](" << rel << ") |\n";
  }
  for (const StageReport& s : stages) {
    md << "\n## " << s.name << "\n\n";
    const std::string summary = (fs::path(s.output_dir) / kSummaryFile).string();
    if (fs::exists(summary)) md << ReadText(summary) << "\n";
    for (const std::string& file : FilesOf(run_dir, s.output_dir)) {
      if (IsPicture(file)) {
        md << "![" << file << "](" << file << ")\n\n";
      } else {
        md << "- [" << file << "](" << file << ")\n";
      }
    }
  }
  return md.str();
}

std::string ReportHtml(const std::string& run_dir, const ReportInfo& info,
                       const std::vector<StageReport>& stages) {
  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << Escape(info.title)
       << "</title>\n<style>body{font-family:sans-serif;max-width:1100px;margin:auto}"
          "table{border-collapse:collapse}td,th{border:1px solid #999;padding:2px 8px}"
          "img{max-width:100%}pre{background:#f4f4f4;padding:6px}</style></head><body>\n";
  html << "<h1>" << Escape(info.title) << "</h1>\n";
  for (const std::string& line : info.notes) html << "<p>" << Escape(line) << "</p>\n";
  html << "<table><tr><th>stage</th><th>status</th><th>output</th></tr>\n";
  for (const StageReport& s : stages) {
    const std::string rel = fs::relative(s.output_dir, run_dir).generic_string();
    html << "<tr><td>" << Escape(s.name) << "</td><td>" << Escape(Status(s))
         << "</td><td><a href=\"" << Escape(rel) << "\">" << Escape(rel) << "</a></td></tr>\n";
  }
  html << "</table>\n";
  for (const StageReport& s : stages) {
    html << "<h2>" << Escape(s.name) << "</h2>\n";
    const std::string summary = (fs::path(s.output_dir) / kSummaryFile).string();
    if (fs::exists(summary)) html << SummaryHtml(ReadText(summary));
    html << "<ul>\n";
    for (const std::string& file : FilesOf(run_dir, s.output_dir)) {
      html << "<li><a href=\"" << Escape(file) << "\">" << Escape(file) << "</a>";
      if (IsPicture(file))
        html << "<br><img src=\"" << Escape(file) << "\" alt=\"" << Escape(file) << "\">";
      html << "</li>\n";
    }
    html << "</ul>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

void WriteReports(const std::string& run_dir, const ReportInfo& info,
                  const std::vector<StageReport>& stages) {
  WriteFileAtomically((fs::path(run_dir) / "report.md").string(),
                      ReportMarkdown(run_dir, info, stages));
  WriteFileAtomically((fs::path(run_dir) / "report.html").string(),
                      ReportHtml(run_dir, info, stages));
}

}  // namespace actsee::pipeline
