// cdpr_dgp._core, the C++ half of the Python module: a config as text in (the YAML keys of the
// command line's files, as JSON), the run's output files as text out, made by the same code as
// the command line's (io/run_report.hpp), so both agree to the bit. The work runs on threads of
// its own with the GIL released; the calling thread waits and polls Python's signal handlers, so
// Ctrl-C stops every thread at its next chunk of bisections and raises KeyboardInterrupt. No
// MPI: the module links the core library only.
#include <atomic>
#include <chrono>
#include <exception>
#include <future>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "cdpr/interval/fp_state.hpp"
#include "cdpr/io/config.hpp"
#include "cdpr/io/run_report.hpp"
#include "cdpr/parallel/rank_stats.hpp"
#include "cdpr/solve/serial_driver.hpp"

namespace py = pybind11;
using namespace cdpr;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One run: the search of every instance, then the report, with `stop` polled between chunks.
struct Run {
    io::Config config;
    std::optional<io::ProblemCache> problems;  // of `config`: built once the config is in place
    solve::BatchResult result;
    io::RunReport report;
};

// Searches the instances on `workers` threads, each taking the next instance when done (one
// search per instance: the same as run alone). With one worker the batch is searched as the
// command line does (SerialDriver::run_batch: max_boxes counts for the whole batch); with more,
// max_boxes counts per instance. max_time counts from the start of the call in both cases.
solve::BatchResult search(const Run& run, int workers, const std::atomic<bool>& stop, Clock::time_point start) {
    const io::Config& config = run.config;
    const io::ProblemCache& systems = *run.problems;
    const std::size_t n = systems.size();
    auto control_from_now = [&] {
        solve::DriveControl control;
        control.limits = config.limits;
        control.limits.max_time_s = config.limits.max_time_s - seconds_since(start);
        control.interrupted = [&stop] { return stop.load(); };
        return control;
    };
    if (workers <= 1 || n == 1) {
        std::vector<solve::DriveState> from(n, solve::DriveState::start());
        solve::SerialDriver driver(systems, config.options);
        return driver.run_batch(std::move(from), control_from_now());
    }
    solve::BatchResult out;
    out.instances.resize(n);
    out.size = n;
    std::vector<char> started(n, 0);
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};  // one thread's exception stops the others too
    std::exception_ptr failure;
    std::mutex failure_mutex;
    auto fail = [&](std::exception_ptr e) {
        const std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = e;
        failed = true;
    };
    auto take_instances = [&] {
        const interval::ScopedFpState fp;  // this thread's own floating-point state
        try {
            for (std::size_t k; !stop.load() && !failed.load() && (k = next.fetch_add(1)) < n;) {
                started[k] = 1;
                solve::DriveControl control = control_from_now();
                control.interrupted = [&] { return stop.load() || failed.load(); };
                const std::shared_ptr<const solve::System> system = systems.system(k);
                solve::SerialDriver driver(*system, config.options);
                out.instances[k] = driver.run(solve::DriveState::start(), control);
            }
        } catch (...) {
            fail(std::current_exception());
        }
    };
    std::vector<std::thread> threads;
    try {
        for (int w = 0; w < workers && static_cast<std::size_t>(w) < n; ++w) threads.emplace_back(take_instances);
    } catch (...) {  // no more threads to be had: the ones started stop, then it is raised
        fail(std::current_exception());
    }
    for (std::thread& t : threads) t.join();
    if (failure) std::rethrow_exception(failure);
    for (std::size_t k = 0; k < n; ++k) {
        solve::DriveResult& r = out.instances[k];
        if (!started[k]) r.fresh = true, r.stopped_by = solve::StopReason::Interrupted;
        if (out.stopped_by == solve::StopReason::None) out.stopped_by = r.stopped_by;
    }
    out.solve_s = seconds_since(start);
    return out;
}

void run_all(Run& run, int workers, const std::atomic<bool>& stop) {
    const auto start = Clock::now();
    const interval::ScopedFpState fp;
    run.result = search(run, workers, stop, start);
    // max_boxes as in the search: for the whole batch on one thread, per instance on several
    // (its search's boxes and its own lift's).
    const bool per_instance = workers > 1 && run.problems->size() > 1;
    const std::uint64_t search_boxes = run.result.stats().boxes;
    const io::ReportStop stop_report = [&](std::size_t instance, std::uint64_t instance_boxes, std::uint64_t lift_boxes) {
        if (stop.load()) return solve::StopReason::Interrupted;
        if (seconds_since(start) > run.config.limits.max_time_s) return solve::StopReason::MaxTime;
        const std::uint64_t boxes = per_instance ? run.result.instances[instance].stats.boxes + instance_boxes
                                                 : search_boxes + lift_boxes;
        if (boxes >= run.config.limits.max_boxes) return solve::StopReason::MaxBoxes;
        return solve::StopReason::None;
    };
    run.report = io::report_run(run.config, *run.problems, run.result, stop_report);
    run.report.summary.total_s = seconds_since(start);
    run.report.summary.max_rss_kb = parallel::peak_rss_kb();  // the Python process's, interpreter included
}

// Runs `body` on a thread of its own, the GIL released, polling Python's signal handlers every
// 20 ms: a pending KeyboardInterrupt (or any exception a handler raises) sets `stop`, waits for
// the thread and is raised. Python runs signal handlers in its main thread only: a solve called
// from another thread is not stopped by Ctrl-C (docs/user-guide.md, "From Python").
void run_interruptible(const std::function<void()>& body, std::atomic<bool>& stop) {
    std::exception_ptr failure;
    std::optional<py::error_already_set> signal;
    {
        py::gil_scoped_release released;
        std::promise<void> done;
        std::future<void> finished = done.get_future();
        std::thread thread([&] {
            try {
                body();
            } catch (...) {
                failure = std::current_exception();
            }
            done.set_value();
        });
        while (finished.wait_for(std::chrono::milliseconds(20)) != std::future_status::ready) {
            if (signal) continue;
            py::gil_scoped_acquire held;
            if (PyErr_CheckSignals() != 0) {
                signal.emplace();  // takes the pending exception
                stop = true;
            }
        }
        thread.join();
    }
    if (signal) throw std::move(*signal);
    if (failure) std::rethrow_exception(failure);
}

io::Config load(const std::string& text, const std::string& name) {
    try {
        return io::load_config_text(text, name);
    } catch (const io::ConfigError& e) {
        throw py::value_error(e.what());
    }
}

// {"files": {name: text}, "status": ...}: the output folder of the command line for this config.
py::dict solve_config(const std::string& config_text, const std::string& name, int workers) {
    if (workers < 1) throw py::value_error("workers: must be a whole number >= 1, got " + std::to_string(workers));
    Run run{load(config_text, name), {}, {}, {}};
    {
        const interval::ScopedFpState fp;  // the domain's enclosures, whatever the caller's state
        try {
            run.problems.emplace(run.config);
        } catch (const io::ConfigError& e) {
            throw py::value_error(e.what());
        }
    }
    // The work sets its own state on its threads; the polling thread keeps the caller's, so
    // Python's signal handlers run as they would anywhere.
    std::atomic<bool> stop{false};
    run_interruptible([&] { run_all(run, workers, stop); }, stop);
    std::vector<std::pair<std::string, std::string>> texts;
    {
        const interval::ScopedFpState fp;  // printf rounds in the current mode too
        texts = io::output_files(run.config, *run.problems, run.report, run.result);
        texts.emplace_back("summary.json", io::summary_text(run.report.summary));
    }
    py::dict files;
    for (const auto& [file, text] : texts) files[py::str(file)] = py::bytes(text);
    return files;
}

// The config file as read (JSON text, scalars typed), validated; ValueError naming file:line.
std::string read_config(const std::string& path) {
    try {
        return io::load_config(path).as_read.dump();
    } catch (const io::ConfigError& e) {
        throw py::value_error(e.what());
    }
}

}  // namespace

PYBIND11_MODULE(_core, m) {
    m.doc() = "The C++ core of cdpr_dgp (use the functions of the cdpr_dgp package).";
    m.def("solve", &solve_config, py::arg("config_text"), py::arg("name"), py::arg("workers"),
          "Solves a config given as JSON text; returns the output folder's files {name: bytes}.");
    m.def("read_config", &read_config, py::arg("path"), "A config file as read, validated, as JSON text.");
}
