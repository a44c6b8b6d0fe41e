// `motex-cli batch`: synthesize from every clip of folders or files, one clip at a time, for
// pipelines that run unattended over thousands of clips. A clip that fails is reported and
// the batch goes on. Each clip's motion, result and metrics live only while it is processed,
// so memory stays flat however many clips there are (the CSV shows VmRSS after each clip).
// Past one machine: --shard K/N takes one share of the clips (batch_shard.h says how), writing
// exactly the outputs the whole batch would; --resume skips outputs already written, which are
// complete because every output is written to a temporary file and renamed into place.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "app/cli/batch_shard.h"
#include "app/cli/commands.h"
#include "app/cli/parameter_flags.h"
#include "app/cli/progress.h"
#include "app/cli/quality.h"
#include "core/io/atomic_file.h"
#include "core/synth/synthesis.h"

namespace motex::cli {

namespace {

namespace fs = std::filesystem;

struct BatchOptions {
    std::vector<std::string> inputs;  // files and folders
    std::string asf;
    double fps = 0.0;
    bool keep_rest_frame = false;
    ParameterFlags parameters;
    SynthesisSettings settings;  // from the flags, before each clip's --seconds
    double seconds = 0.0;
    std::string out_dir;
    std::string format = "bvh";
    std::string report_csv;
    int jobs = 1;
    std::string shard_text;  // --shard K/N, empty for the whole batch
    bool resume = false;
};

// One clip's outcome: a CSV row.
struct ClipRow {
    std::string file;
    std::string output;    // empty when the clip failed
    std::string error;     // empty when it succeeded
    bool skipped = false;  // --resume found its output already written
    int frames_in = 0;
    int frames_out = 0;
    std::optional<double> skate_input, skate_before, skate_after, coverage;
    double ms = 0.0;
    double rss_mb = 0.0;
    double peak_rss_mb = 0.0;
};

// ---- memory -------------------------------------------------------------------------

// VmRSS and VmHWM (the peak so far) of this process, in MB; 0 where /proc does not say.
struct ProcessMemory {
    double rss_mb = 0.0;
    double peak_rss_mb = 0.0;
};

ProcessMemory process_memory() {
    ProcessMemory memory;
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line)) {
        const auto kilobytes = [&](const char* key) { return std::atof(line.c_str() + std::strlen(key)) / 1024.0; };
        if (line.rfind("VmRSS:", 0) == 0)
            memory.rss_mb = kilobytes("VmRSS:");
        else if (line.rfind("VmHWM:", 0) == 0)
            memory.peak_rss_mb = kilobytes("VmHWM:");
    }
    return memory;
}

// ---- finding the clips -------------------------------------------------------------

std::string lower_extension(const fs::path& path) {
    std::string ext = path.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext;
}

bool is_clip_file(const fs::path& path) {
    const std::string ext = lower_extension(path);
    return ext == ".bvh" || ext == ".amc" || ext == ".gltf" || ext == ".glb";
}

// Every clip under the inputs, sorted by path (bytes, not the locale) and each once: a folder
// gives its clip files (recursively), a file is taken as given (its load says if it is not a
// motion). A missing input is kept, to fail. Sorting makes the outputs' names (and so the
// shards) the same whatever order a shell's glob gave the files in.
std::vector<std::string> collect_clips(const std::vector<std::string>& inputs) {
    std::vector<std::string> clips;
    for (const std::string& input : inputs) {
        std::error_code ec;
        if (!fs::is_directory(input, ec)) {
            clips.push_back(input);
            continue;
        }
        const auto options =
            fs::directory_options::follow_directory_symlink | fs::directory_options::skip_permission_denied;
        for (fs::recursive_directory_iterator it(input, options, ec), end; !ec && it != end; it.increment(ec))
            if (it->is_regular_file(ec) && is_clip_file(it->path())) clips.push_back(it->path().string());
    }
    std::sort(clips.begin(), clips.end());
    clips.erase(std::unique(clips.begin(), clips.end()), clips.end());
    return clips;
}

// OUT/<stem>.<format>, with "-2", "-3", ... where two clips share a stem.
std::vector<std::string> output_paths(const std::vector<std::string>& clips, const BatchOptions& options) {
    std::vector<std::string> outputs;
    std::set<std::string> taken;
    for (const std::string& clip : clips) {
        const std::string stem = fs::path(clip).stem().string();
        std::string name = stem;
        for (int n = 2; !taken.insert(name).second; ++n) name = stem + "-" + std::to_string(n);
        outputs.push_back((fs::path(options.out_dir) / (name + "." + options.format)).string());
    }
    return outputs;
}

// One clip to synthesize and where its output goes.
struct BatchItem {
    std::string clip;
    std::string output;
};

// The clips of shard K of N, each with the output the whole batch gives it: names are chosen
// over every clip first, so a shard writes the same names the unsharded batch does.
std::vector<BatchItem> shard_items(const std::vector<std::string>& clips, const BatchOptions& options,
                                   const Shard& shard) {
    const std::vector<std::string> outputs = output_paths(clips, options);
    std::vector<BatchItem> items;
    for (std::size_t i = 0; i < clips.size(); ++i)
        if (shard_of(fs::path(outputs[i]).stem().string(), shard.count) == shard.index)
            items.push_back({clips[i], outputs[i]});
    return items;
}

// An output that exists is complete (written to a temporary file, then renamed); an empty one
// was not written by motex, so it is done again.
bool already_written(const std::string& output) {
    std::error_code ec;
    return fs::is_regular_file(output, ec) && fs::file_size(output, ec) > 0 && !ec;
}

// ---- one clip ----------------------------------------------------------------------

std::optional<double> skate_ratio(const MotionMetrics& metrics) {
    if (!metrics.skate) return std::nullopt;
    return metrics.skate->ratio;
}

// Loads, synthesizes and saves one clip; everything it allocates is freed on return.
Status synthesize_clip(const BatchOptions& options, const std::string& file, const std::string& output, ClipRow& row) {
    Result<Motion> clip = load_motion(file, LoadOptions{options.asf, options.fps, !options.keep_rest_frame});
    if (!clip) return clip.error();
    print_warnings(*clip, stdout);
    row.frames_in = clip->frame_count();
    SynthesisSettings settings = options.settings;
    if (options.seconds > 0.0) settings.frames = static_cast<int>(std::lround(options.seconds * clip->fps));
    if (Status valid = validate(settings); !valid) return make_error(file, valid.error().message);
    const std::vector<Motion> clips = {std::move(*clip)};
    // One clip at a time shows that clip's progress; several at once show the clips done.
    Result<SynthesisResult> result = options.jobs == 1
                                         ? synthesize_with_progress(clips, settings, fs::path(file).filename().string())
                                         : synthesize(clips, settings);
    if (!result) return make_error(file, result.error().message);
    if (Status saved = save_motion(result->motion, output); !saved) return saved;
    row.output = output;
    row.frames_out = result->motion.frame_count();
    row.skate_input = skate_ratio(compute_metrics(clips.front()));
    const MotionMetrics metrics = output_metrics(clips, *result);
    row.skate_after = skate_ratio(metrics);
    row.skate_before = result->cleanup ? std::optional<double>(result->cleanup->before.ratio) : row.skate_after;
    if (metrics.coverage) row.coverage = metrics.coverage->ratio;
    return Ok{};
}

ClipRow process_clip(const BatchOptions& options, const std::string& file, const std::string& output) {
    ClipRow row;
    row.file = file;
    if (options.resume && already_written(output)) {
        row.output = output;
        row.skipped = true;
        return row;
    }
    const auto start = std::chrono::steady_clock::now();
    if (Status done = synthesize_clip(options, file, output, row); !done) {
        Error error = done.error();
        if (error.file.empty()) error.file = file;
        row.error = error.to_string();
        row.output.clear();
    }
    row.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    const ProcessMemory memory = process_memory();
    row.rss_mb = memory.rss_mb;
    row.peak_rss_mb = memory.peak_rss_mb;
    return row;
}

// ---- output ------------------------------------------------------------------------

std::string csv_field(const std::string& text) {
    if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
    std::string quoted = "\"";
    for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
    return quoted + "\"";
}

std::string csv_number(const std::optional<double>& value, int decimals) {
    return value ? fmt::format("{:.{}f}", *value, decimals) : std::string();
}

constexpr const char* kCsvHeader =
    "file,status,frames_in,frames_out,method,skate_input,skate_before,skate_after,coverage,ms,rss_mb,peak_rss_mb,"
    "output,error\n";

// A skipped clip was not loaded or measured here: only its file, status and output.
std::string skipped_csv_row(const ClipRow& row, const std::string& method) {
    return fmt::format("{},skipped,,,{},,,,,,,,{},\n", csv_field(row.file), method, csv_field(row.output));
}

std::string csv_row(const ClipRow& row, const std::string& method) {
    if (row.skipped) return skipped_csv_row(row, method);
    return fmt::format("{},{},{},{},{},{},{},{},{},{:.1f},{:.1f},{:.1f},{},{}\n", csv_field(row.file),
                       row.error.empty() ? "ok" : "error", row.frames_in, row.frames_out, method,
                       csv_number(row.skate_input, 4), csv_number(row.skate_before, 4), csv_number(row.skate_after, 4),
                       csv_number(row.coverage, 3), row.ms, row.rss_mb, row.peak_rss_mb, csv_field(row.output),
                       csv_field(row.error));
}

void print_row(const ClipRow& row) {
    if (!row.error.empty()) {
        std::fprintf(stderr, "%s\n", row.error.c_str());
        return;
    }
    if (row.skipped) {
        fmt::print("skipped {}: already written (--resume)\n", row.output);
        return;
    }
    fmt::print("wrote {}: {} frames from {} ({} frames) in {:.0f} ms, RSS {:.1f} MB (peak {:.1f})\n", row.output,
               row.frames_out, row.file, row.frames_in, row.ms, row.rss_mb, row.peak_rss_mb);
}

// ---- the batch ---------------------------------------------------------------------

// Runs the clips on `jobs` threads; rows are printed and kept in input order as they finish.
std::vector<ClipRow> process_all(const BatchOptions& options, const std::vector<BatchItem>& items) {
    std::vector<std::optional<ClipRow>> rows(items.size());
    std::mutex mutex;
    std::size_t next_to_print = 0;
    std::atomic<std::size_t> next_to_take{0};
    ProgressLine clips_done;
    std::size_t finished = 0;
    const auto work = [&]() {
        for (std::size_t i = next_to_take++; i < items.size(); i = next_to_take++) {
            ClipRow row = process_clip(options, items[i].clip, items[i].output);
            const std::lock_guard<std::mutex> lock(mutex);
            rows[i] = std::move(row);
            ++finished;
            clips_done.clear();
            for (; next_to_print < rows.size() && rows[next_to_print]; ++next_to_print) print_row(*rows[next_to_print]);
            std::fflush(stdout);
            if (options.jobs > 1) clips_done.show(fmt::format("  batch: {} of {} clips done", finished, items.size()));
        }
    };
    const int threads = std::min<int>(options.jobs, static_cast<int>(std::max<std::size_t>(items.size(), 1)));
    if (threads <= 1) {
        work();
    } else {
        std::vector<std::thread> pool;
        for (int t = 0; t < threads; ++t) pool.emplace_back(work);
        for (std::thread& thread : pool) thread.join();
    }
    std::vector<ClipRow> out;
    for (std::optional<ClipRow>& row : rows) out.push_back(std::move(*row));
    return out;
}

// "batch: 4 clip(s), 3 ok, 1 failed[, 2 skipped (already written)]; RSS ...": the RSS figures
// are over the clips synthesized here.
void print_summary(const std::vector<ClipRow>& rows, bool resume) {
    int ok = 0, failed = 0, skipped = 0;
    std::vector<const ClipRow*> measured;
    for (const ClipRow& row : rows) {
        skipped += row.skipped ? 1 : 0;
        failed += row.error.empty() ? 0 : 1;
        ok += !row.skipped && row.error.empty() ? 1 : 0;
        if (!row.skipped) measured.push_back(&row);
    }
    std::string line = fmt::format("batch: {} clip(s), {} ok, {} failed", rows.size(), ok, failed);
    if (resume) line += fmt::format(", {} skipped (already written)", skipped);
    if (!measured.empty()) {
        double peak = 0.0;
        for (const ClipRow* row : measured) peak = std::max(peak, row->peak_rss_mb);
        line += fmt::format("; RSS after the first clip {:.1f} MB, after the last {:.1f} MB, peak {:.1f} MB",
                            measured.front()->rss_mb, measured.back()->rss_mb, peak);
    }
    fmt::print("{}\n", line);
}

int run_batch(BatchOptions options) {
    if (Status set = options.parameters.apply(options.settings); !set) {
        std::fprintf(stderr, "motex-cli batch: error: %s\n", set.error().message.c_str());
        return kExitBadUsage;
    }
    Result<Shard> shard = options.shard_text.empty() ? Result<Shard>(Shard{}) : parse_shard(options.shard_text);
    if (!shard) {
        std::fprintf(stderr, "motex-cli batch: error: %s\n", shard.error().message.c_str());
        return kExitBadUsage;
    }
    const std::vector<std::string> clips = collect_clips(options.inputs);
    if (clips.empty()) {
        std::fprintf(stderr,
                     "motex-cli batch: error: expected clips (.bvh, .amc, .gltf, .glb) in the inputs, found none\n");
        return kExitBadInput;
    }
    std::error_code ec;
    fs::create_directories(options.out_dir, ec);
    if (!fs::is_directory(options.out_dir, ec))
        return report(make_error(options.out_dir, "expected a folder for the outputs (--out-dir), cannot create it"));

    const std::vector<BatchItem> items = shard_items(clips, options, *shard);
    if (shard->count > 1)
        fmt::print("batch: shard {}/{} takes {} of the {} clip(s)\n", shard->index, shard->count, items.size(),
                   clips.size());
    const std::vector<ClipRow> rows = process_all(options, items);
    std::string csv = kCsvHeader;
    int failed = 0;
    for (const ClipRow& row : rows) {
        csv += csv_row(row, method_name(options.settings.method));
        failed += row.error.empty() ? 0 : 1;
    }
    print_summary(rows, options.resume);
    if (!options.report_csv.empty()) {
        if (Status saved = write_file_atomic(options.report_csv, csv); !saved) return report(saved.error());
        fmt::print("wrote {}\n", options.report_csv);
    }
    return failed > 0 ? kExitBadInput : kExitOk;
}

}  // namespace

Command add_batch_command(CLI::App& app) {
    auto options = std::make_shared<BatchOptions>();
    BatchOptions& o = *options;
    CLI::App* command = app.add_subcommand(
        "batch",
        "Synthesize from every clip of folders or files, one output per clip; failures are reported and skipped");
    command->add_option("INPUT", o.inputs, "Clip files and folders (searched recursively for .bvh, .amc, .gltf, .glb)")
        ->required();
    command->add_option("--asf", o.asf, "ASF skeleton for .amc files (default: the single .asf beside each)");
    command->add_option("--fps", o.fps, "Frame rate of .amc files (default 120), or glTF sampling rate (default 30)")
        ->check(CLI::PositiveNumber);
    command->add_flag("--keep-rest-frame", o.keep_rest_frame,
                      "Keep a synthetic rest-pose first frame (cgspeed CMU BVH conversions); left out by default");
    o.parameters.add_to(*command);
    command
        ->add_option("--seconds", o.seconds, "Output length in seconds of each clip's frame rate (instead of --frames)")
        ->check(CLI::PositiveNumber)
        ->excludes(o.parameters.option("frames"));
    command->add_option("--out-dir", o.out_dir, "Folder for the outputs, OUT/<clip name>.<format> (created)")
        ->required();
    command->add_option("--format", o.format, "bvh or glb (default bvh)")->check(CLI::IsMember({"bvh", "glb"}));
    command->add_option("--report-csv", o.report_csv,
                        "CSV, one line per clip: frames, skate, coverage, ms, VmRSS and peak RSS after it, error");
    command->add_option("--jobs", o.jobs, "Clips synthesized at once (default 1)")->check(CLI::Range(1, 64));
    command->add_option("--shard", o.shard_text,
                        "K/N: synthesize only share K of N (1 <= K <= N), chosen by each output's name, so N "
                        "machines together write exactly the whole batch's outputs");
    command->add_flag("--resume", o.resume,
                      "Skip clips whose output is already written (outputs are written whole or not at all)");
    return {command, [options]() { return run_batch(*options); }};
}

}  // namespace motex::cli
