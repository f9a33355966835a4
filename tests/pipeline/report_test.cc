// Tests of pipeline/report.h: report.html renders each stage's summary.md as
// Markdown (a table becomes <table>, a code fence <pre><code>, a heading
// sits under the stage's <h2>), in cmark-gfm's safe mode (HTML in a summary
// never reaches the page as HTML, an unsafe link loses its target), while
// report.md keeps the summary as it is.
#include "pipeline/report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/temp_dir.h"

namespace actsee::pipeline {
namespace {

namespace fs = std::filesystem;

// A run directory with one stage whose summary.md is `summary`.
struct OneStageRun {
  explicit OneStageRun(const std::string& summary) {
    fs::create_directories(dir.path() / "out" / "stage");
    dir.Write("out/stage/summary.md", summary);
    dir.Write("out/stage/table1.csv", "a,b\n");
    StageReport s;
    s.name = "benchmark-table";
    s.output_dir = dir.File("out/stage");
    stages.push_back(s);
    info.title = "test <run>";
  }
  std::string Html() const { return ReportHtml(dir.path().string(), info, stages); }
  std::string Markdown() const { return ReportMarkdown(dir.path().string(), info, stages); }
  actsee::testing::TempDir dir;
  ReportInfo info;
  std::vector<StageReport> stages;
};

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(PipelineReport, SummaryTablesAndCodeFencesBecomeHtml) {
  const std::string summary =
      "# Table I\n\n"
      "| planner | reward |\n|---|---:|\n| despot | 12.5 |\n| greedy | -3 |\n\n"
      "```\nactsee benchmark --runs 2\n```\n\n"
      "A line with `code`, *emphasis* and a [link](table1.csv).\n";
  const OneStageRun run(summary);
  const std::string html = run.Html();
  EXPECT_TRUE(Has(html, "<h2>benchmark-table</h2>\n<h3>Table I</h3>")) << html;
  EXPECT_TRUE(Has(html, "<table>")) << html;
  EXPECT_TRUE(Has(html, "<th>planner</th>")) << html;
  EXPECT_TRUE(Has(html, "<th align=\"right\">reward</th>")) << html;
  EXPECT_TRUE(Has(html, "<td>despot</td>")) << html;
  EXPECT_TRUE(Has(html, "<td align=\"right\">-3</td>")) << html;
  EXPECT_TRUE(Has(html, "<pre><code>actsee benchmark --runs 2\n</code></pre>")) << html;
  EXPECT_TRUE(Has(html, "<code>code</code>, <em>emphasis</em>")) << html;
  EXPECT_TRUE(Has(html, "<a href=\"table1.csv\">link</a>")) << html;
  // No Markdown left as text: no pipes of the table, no fences.
  EXPECT_FALSE(Has(html, "| despot |")) << html;
  EXPECT_FALSE(Has(html, "|---|")) << html;
  EXPECT_FALSE(Has(html, "```")) << html;
  EXPECT_FALSE(Has(html, "<pre>#")) << html;  // the summary is not one <pre> block
  EXPECT_TRUE(Has(html, "<title>test &lt;run&gt;</title>")) << html;
  // report.md keeps the summary's Markdown as it is.
  EXPECT_TRUE(Has(run.Markdown(), summary)) << run.Markdown();
}

TEST(PipelineReport, HtmlInASummaryIsNotPassedThrough) {
  const OneStageRun run(
      "<script>alert(1)</script>\n\n"
      "A <b onclick=\"alert(2)\">bold</b> word, [a link](javascript:alert(3)) and "
      "![a picture](javascript:alert(4)).\n\n"
      "| a | b |\n|---|---|\n| <img src=x onerror=alert(5)> | 1 < 2 & 3 |\n\n"
      "```\n<script>alert(6)</script>\n```\n");
  const std::string html = run.Html();
  for (const char* unsafe :
       {"<script", "onclick", "onerror", "javascript:", "<b ", "<img src=\"x"}) {
    EXPECT_FALSE(Has(html, unsafe)) << unsafe << "\n" << html;
  }
  EXPECT_TRUE(Has(html, "<!-- raw HTML omitted -->")) << html;
  EXPECT_TRUE(Has(html, "<a href=\"\">a link</a>")) << html;
  EXPECT_TRUE(Has(html, "<td>1 &lt; 2 &amp; 3</td>")) << html;
  EXPECT_TRUE(Has(html, "<pre><code>&lt;script&gt;alert(6)&lt;/script&gt;\n</code></pre>")) << html;
  // The rest of the page still comes: the stage's file list after it.
  EXPECT_TRUE(Has(html, "<a href=\"out/stage/table1.csv\">")) << html;
}

}  // namespace
}  // namespace actsee::pipeline
