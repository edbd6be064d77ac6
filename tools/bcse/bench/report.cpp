#include "report.hpp"

#include "bcse/framework/data_dir.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

namespace bcse::bench {
namespace fs = std::filesystem;
using nlohmann::json;

Interval wilson(int k, int n, double z) {
  if (n <= 0) return {0, 0};
  const double p = double(k) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n)) / (1 + z2 / n);
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

std::string default_plot_script() {
  // share/bcse/bench_plots.py of the install or the build tree (bcse/framework/data_dir.hpp).
  std::error_code ec;
  for (const fs::path& d : data_dirs())
    if (fs::exists(d / "bench_plots.py", ec)) return (d / "bench_plots.py").string();
  return {};
}

namespace {

struct Ep {
  const Planned* plan;
  json line;
  std::string record;  ///< episode folder relative to the report folder
};

// Optional boolean result: null when the pipeline does not record it.
std::optional<bool> flag(const json& r, const char* k) {
  if (!r.contains(k) || !r[k].is_boolean()) return std::nullopt;
  return r[k].get<bool>();
}

std::string fmt(double v, int digits = 2) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", digits, v);
  return b;
}
std::string pct(int k, int n) { return n ? fmt(100.0 * k / n, 0) + "%" : "n/a"; }

struct Counter {
  int n = 0, k = 0;
  bool measured = false;  ///< some episode recorded the key
  std::string str() const { return measured ? std::to_string(k) + "/" + std::to_string(n) + " (" + pct(k, n) + ")" : "N/A"; }
};

struct Mean {
  double sum = 0;
  int n = 0;
  void add(const json& v) {
    if (v.is_number()) {
      sum += v.get<double>();
      ++n;
    }
  }
  bool any() const { return n > 0; }
  double value() const { return n ? sum / n : 0; }
  std::string str() const { return n ? fmt(value()) : "n/a"; }
};

struct Row {
  std::map<std::string, Mean> views_by_scene;
  Mean views;
  int episodes = 0, success = 0, errors = 0;
  Counter collisions, abstentions;
  std::set<std::string> method_gt;
  std::map<std::string, std::array<Counter, 3>> stages;  ///< condition -> localized, planned, grasped
  std::map<std::string, int> stage_n;
};

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  return o;
}
std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c);
  return o + "\"";
}

// Markdown table -> HTML table (the page shows the same tables as summary.md).
std::string md_table_to_html(const std::vector<std::vector<std::string>>& rows) {
  std::string h = "<table>\n";
  for (size_t i = 0; i < rows.size(); ++i) {
    h += "<tr>";
    for (const auto& c : rows[i]) h += (i ? "<td>" : "<th>") + html_escape(c) + (i ? "</td>" : "</th>");
    h += "</tr>\n";
  }
  return h + "</table>\n";
}
std::string md_table(const std::vector<std::vector<std::string>>& rows) {
  std::string m;
  for (size_t i = 0; i < rows.size(); ++i) {
    m += "|";
    for (const auto& c : rows[i]) m += " " + c + " |";
    m += "\n";
    if (i == 0) {
      m += "|";
      for (size_t j = 0; j < rows[i].size(); ++j) m += j ? " ---: |" : " --- |";
      m += "\n";
    }
  }
  return m;
}

}  // namespace

std::string write_report(const Plan& plan, const fs::path& dir, const ReportOptions& opt) {
  std::map<EpisodeKey, json> lines;
  for (const auto& l : read_complete_lines(dir / "episodes.jsonl"))
    if (auto k = key_of_line(l)) lines.emplace(*k, json::parse(l));
  std::map<EpisodeKey, std::string> records;
  for (const auto& l : read_complete_lines(dir / "timings.jsonl"))
    if (auto k = key_of_line(l)) records.emplace(*k, json::parse(l).value("record", ""));

  std::vector<Ep> eps;
  size_t missing = 0, filtered = 0;
  for (const auto& p : plan.episodes) {
    auto it = lines.find(p.key);
    if (it == lines.end()) {
      ++missing;
      continue;
    }
    const bool method_gt = it->second.value("used_ground_truth", false);
    if ((opt.filter == GroundTruthFilter::None && method_gt) || (opt.filter == GroundTruthFilter::Only && !method_gt)) {
      ++filtered;
      continue;
    }
    eps.push_back({&p, it->second, records.count(p.key) ? records[p.key] : ""});
  }

  std::map<std::string, Row> rows;
  std::vector<std::string> conditions;
  for (const auto& e : eps) {
    Row& r = rows[e.plan->key.pipeline];
    const json& res = e.line["results"];
    ++r.episodes;
    r.views.add(res["views"]);
    r.views_by_scene[e.plan->key.scene].add(res["views"]);
    if (flag(res, "success").value_or(false)) ++r.success;
    if (e.line.value("status", "") == "error") ++r.errors;
    for (auto* c : {&r.collisions, &r.abstentions}) ++c->n;
    if (auto c = flag(res, "collision")) r.collisions.measured = true, r.collisions.k += *c;
    if (auto a = flag(res, "abstained")) r.abstentions.measured = true, r.abstentions.k += *a;
    for (const auto& g : e.line["method_ground_truth"]) r.method_gt.insert(g.get<std::string>());
    // The cascade: a later stage counts only where no earlier stage failed.
    const std::string& cond = e.plan->condition;
    if (std::find(conditions.begin(), conditions.end(), cond) == conditions.end()) conditions.push_back(cond);
    auto& st = r.stages[cond];
    auto loc = flag(res, "localized"), plan_ok = flag(res, "planned"), grasp = flag(res, "success");
    for (auto& c : st) ++c.n;
    if (loc) st[0].measured = true, st[0].k += *loc;
    if (plan_ok) st[1].measured = true, st[1].k += (*plan_ok && loc.value_or(true));
    if (grasp) st[2].measured = true, st[2].k += (*grasp && plan_ok.value_or(true) && loc.value_or(true));
  }
  std::sort(conditions.begin(), conditions.end(), [](const std::string& a, const std::string& b) {
    auto rank = [](const std::string& c) { return c == "visible" ? 0 : c == "occluded" ? 1 : 2; };
    return rank(a) < rank(b);
  });

  // Table 1: views per scene, overall views, grasp success with its interval.
  std::vector<std::vector<std::string>> t1;
  std::vector<std::string> head = {"Pipeline"};
  for (const auto& s : plan.scene_order) head.push_back(s.empty() ? "(no scene)" : fs::path(s).stem().string());
  for (const char* h : {"Views", "Grasp success", "95% CI", "Collisions", "Abstentions", "Errors", "Method ground truth"})
    head.push_back(h);
  t1.push_back(head);
  std::vector<std::vector<std::string>> t2 = {{"Pipeline", "Condition", "Trials", "Localization", "Planning", "Grasp"}};
  std::string csv = "pipeline,group,episodes,views_mean,views_n,localized,planned,grasped,success,collisions,abstentions,errors,method_ground_truth\n";
  json plot = {{"scenes", json::array()}, {"conditions", conditions}, {"pipelines", json::array()}};
  for (const auto& s : plan.scene_order) plot["scenes"].push_back(s.empty() ? "(no scene)" : fs::path(s).stem().string());
  for (const auto& name : plan.pipelines) {
    if (!rows.count(name)) continue;
    const Row& r = rows[name];
    std::string gt;
    for (const auto& g : r.method_gt) gt += (gt.empty() ? "" : " ") + g;
    const Interval ci = wilson(r.success, r.episodes);
    std::vector<std::string> row = {name};
    json pj = {{"name", name}, {"views_by_scene", json::object()}};
    for (const auto& s : plan.scene_order) {
      auto it = r.views_by_scene.find(s);
      row.push_back(it == r.views_by_scene.end() ? "" : it->second.str());
      const std::string label = s.empty() ? "(no scene)" : fs::path(s).stem().string();
      pj["views_by_scene"][label] = it != r.views_by_scene.end() && it->second.any() ? json(it->second.value()) : json();
    }
    row.insert(row.end(), {r.views.str(), std::to_string(r.success) + "/" + std::to_string(r.episodes) + " (" +
                                               pct(r.success, r.episodes) + ")",
                           "[" + fmt(100 * ci.lo, 0) + "%, " + fmt(100 * ci.hi, 0) + "%]",
                           r.collisions.measured ? std::to_string(r.collisions.k) : "N/A",
                           r.abstentions.measured ? std::to_string(r.abstentions.k) : "N/A", std::to_string(r.errors),
                           gt.empty() ? "none" : gt});
    t1.push_back(row);
    pj["views"] = r.views.any() ? json(r.views.value()) : json();
    pj["success"] = r.episodes ? double(r.success) / r.episodes : 0.0;
    pj["success_ci"] = {ci.lo, ci.hi};
    pj["stages"] = json::object();
    auto csv_row = [&](const std::string& group, int n, const Mean& v, const std::string& l, const std::string& p,
                       const std::string& g, const std::string& succ) {
      csv += csv_field(name) + "," + csv_field(group) + "," + std::to_string(n) + "," + (v.any() ? fmt(v.value(), 4) : "") +
             "," + std::to_string(v.n) + "," + l + "," + p + "," + g + "," + succ + "," +
             (r.collisions.measured ? std::to_string(r.collisions.k) : "") + "," +
             (r.abstentions.measured ? std::to_string(r.abstentions.k) : "") + "," + std::to_string(r.errors) + "," +
             csv_field(gt) + "\n";
    };
    csv_row("all", r.episodes, r.views, "", "", "", std::to_string(r.success));
    for (const auto& s : plan.scene_order)
      if (auto it = r.views_by_scene.find(s); it != r.views_by_scene.end())
        csv_row("scene:" + s, it->second.n, it->second, "", "", "", "");
    for (const auto& c : conditions) {
      auto it = r.stages.find(c);
      if (it == r.stages.end()) continue;
      const auto& st = it->second;
      t2.push_back({name, c, std::to_string(st[0].n), st[0].str(), st[1].str(), st[2].str()});
      auto k = [](const Counter& x) { return x.measured ? std::to_string(x.k) : std::string(); };
      csv_row("condition:" + c, st[0].n, Mean{}, k(st[0]), k(st[1]), k(st[2]), "");
      json sj = {{"trials", st[0].n}};
      const char* names[3] = {"localized", "planned", "grasped"};
      for (int i = 0; i < 3; ++i) sj[names[i]] = st[i].measured ? json(st[i].k) : json();
      pj["stages"][c] = sj;
    }
    plot["pipelines"].push_back(pj);
  }

  std::ostringstream md;
  md << "# Bench: " << plan.name << "\n\n"
     << "Run seed " << plan.seed << ", " << plan.trials << " trial(s) per scene query, " << eps.size()
     << " episode(s) counted";
  if (missing) md << ", " << missing << " not run yet";
  if (filtered)
    md << ", " << filtered << " left out ("
       << (opt.filter == GroundTruthFilter::None ? "a method stage read ground truth" : "no method stage read ground truth")
       << ")";
  md << ".\n\n## Views and grasp success\n\n"
     << "Views per scene and overall are means over trials, failures included (n/a: the pipeline records no `views`). "
     << "Grasp success n/N with its Wilson 95% interval.\n\n"
     << md_table(t1)
     << "\n## Stage breakdown: localization -> planning -> grasp\n\n"
     << "Successive stages: a stage counts only where every earlier stage succeeded. N/A: the pipeline does not "
        "report that stage (no p*, no plan). A target is occluded when it is not visible in the initial view.\n\n"
     << md_table(t2);
  const std::string md_text = md.str();
  write_file_atomic(dir / "summary.md", md_text);
  write_file_atomic(dir / "summary.csv", csv);
  write_file_atomic(dir / "plot_data.json", plot.dump(1) + "\n");

  // Plots through matplotlib; the page lists the ones that were drawn.
  std::vector<std::string> plots;
  for (const char* f : {"plot_views.png", "plot_success.png", "plot_stages.png"}) fs::remove(dir / f);
  if (!opt.plot_script.empty()) {
    // Debian's interpreter, where python3-matplotlib is (a PATH python3 may be another one).
    const std::string py = fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
    const std::string cmd = py + " '" + opt.plot_script + "' '" + dir.string() + "' >'" +
                            (dir / "plots.log").string() + "' 2>&1";
    if (std::system(cmd.c_str()) != 0)
      std::cerr << "warning: plots not drawn (python3 with matplotlib needed): see " << (dir / "plots.log").string() << "\n";
  }
  for (const char* f : {"plot_views.png", "plot_success.png", "plot_stages.png"})
    if (fs::exists(dir / f)) plots.push_back(f);

  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>bcse bench: " << html_escape(plan.name)
    << "</title>\n<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse;margin:1em 0}"
       "td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}td:first-child,th:first-child{text-align:left}"
       "img.plot{max-width:32%;margin:4px}.error{color:#a00}</style>\n"
       "<script>window.addEventListener('load',function(){var im=document.images,ok=0;"
       "for(var i=0;i<im.length;++i)if(im[i].complete&&im[i].naturalWidth>0)++ok;"
       "document.body.setAttribute('data-images-loaded',ok+'/'+im.length);});</script>\n</head><body>\n"
    << "<h1>bcse bench: " << html_escape(plan.name) << "</h1>\n<p>Run seed " << plan.seed << ", " << plan.trials
    << " trial(s), " << eps.size() << " episode(s) counted" << (missing ? ", " + std::to_string(missing) + " not run yet" : "")
    << ". Files: <a href=\"episodes.jsonl\">episodes.jsonl</a>, <a href=\"timings.jsonl\">timings.jsonl</a>, "
       "<a href=\"summary.csv\">summary.csv</a>, <a href=\"summary.md\">summary.md</a>.</p>\n"
    << "<h2>Views and grasp success</h2>\n" << md_table_to_html(t1)
    << "<h2>Stage breakdown: localization &rarr; planning &rarr; grasp</h2>\n" << md_table_to_html(t2);
  if (!plots.empty()) {
    h << "<h2>Plots</h2>\n<p>";
    for (const auto& p : plots) h << "<img class=\"plot\" src=\"" << p << "\" alt=\"" << p << "\">";
    h << "</p>\n";
  }
  h << "<h2>Episodes</h2>\n<table>\n<tr><th>Pipeline</th><th>Scene</th><th>Query</th><th>Trial</th><th>Condition</th>"
       "<th>Status</th><th>Views</th><th>Cause</th><th>Pictures</th></tr>\n";
  for (const auto& e : eps) {
    const auto& k = e.plan->key;
    const std::string status = e.line.value("status", "");
    h << "<tr><td>" << html_escape(k.pipeline) << "</td><td>" << html_escape(k.scene) << "</td><td>" << html_escape(k.query)
      << "</td><td>" << k.trial << "</td><td>" << e.plan->condition << "</td><td" << (status == "error" ? " class=\"error\"" : "")
      << ">" << status << "</td><td>" << (e.line["results"]["views"].is_null() ? "" : e.line["results"]["views"].dump())
      << "</td><td style=\"text-align:left\">" << html_escape(e.line.value("cause", "")) << "</td><td style=\"text-align:left\">";
    std::error_code ec;
    if (!e.record.empty() && fs::is_directory(dir / e.record, ec)) {
      std::vector<std::string> pngs;
      for (auto it = fs::recursive_directory_iterator(dir / e.record, ec); it != fs::recursive_directory_iterator();
           it.increment(ec))
        if (it->path().extension() == ".png") pngs.push_back(fs::relative(it->path(), dir).string());
      std::sort(pngs.begin(), pngs.end());
      h << "<a href=\"" << html_escape(e.record) << "/log.txt\">log</a>";
      for (const auto& p : pngs) h << " <a href=\"" << html_escape(p) << "\">" << html_escape(fs::path(p).filename().string()) << "</a>";
    }
    h << "</td></tr>\n";
  }
  h << "</table>\n</body></html>\n";
  write_file_atomic(dir / "index.html", h.str());
  return md_text;
}

}  // namespace bcse::bench
