// The MPI side of chainlab-cli (mpi_jobs.hpp): the plugin chainlab-mpi.so.
//
// Protocol, all point to point with rank 0:
//   worker → 0  Result: job id, then (cell, payload) pairs; an empty one at start says "ready".
//   0 → worker  Chunk: job id, the job's text when the worker has not seen this job, the cells.
//   0 → worker  Stop: the program ends.
// A worker has at most one chunk at a time, so a result is also its request for the next one.
// Waiting is done by probing and sleeping, not in blocking calls, because Open MPI's blocking
// calls spin: a rank waiting in them would take a core from the ranks that compute.
#include <mpi.h>

#include <chrono>
#include <cstdint>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <thread>

#include "mpi_jobs.hpp"

namespace chainlab::cli {

namespace {

constexpr int kTagResult = 1, kTagChunk = 2, kTagStop = 3;
constexpr auto kPollPause = std::chrono::microseconds(200);
// After a cancel, how long the chunks out are waited for: a cancelled rank answers within a
// step, and a launcher that lost a rank kills the others about a second after its SIGTERM.
constexpr auto kCancelGrace = std::chrono::milliseconds(300);

// Byte buffers of unsigned 64-bit numbers and length-prefixed strings.
class Writer {
  public:
    void number(std::uint64_t v) { append(&v, sizeof v); }
    void text(const std::string& s) {
        number(s.size());
        append(s.data(), s.size());
    }
    const std::vector<char>& bytes() const { return bytes_; }

  private:
    void append(const void* data, std::size_t size) {
        const char* p = static_cast<const char*>(data);
        bytes_.insert(bytes_.end(), p, p + size);
    }
    std::vector<char> bytes_;
};

class Reader {
  public:
    explicit Reader(const std::vector<char>& bytes) : bytes_(bytes) {}
    std::uint64_t number() {
        std::uint64_t v = 0;
        take(&v, sizeof v);
        return v;
    }
    std::string text() {
        const std::uint64_t size = number();
        std::string s(size <= left() ? size : left(), '\0');
        take(s.data(), s.size());
        return s;
    }

  private:
    std::size_t left() const { return bytes_.size() - at_; }
    void take(void* out, std::size_t size) {
        if (size > left()) size = left();
        std::memcpy(out, bytes_.data() + at_, size);
        at_ += size;
    }
    const std::vector<char>& bytes_;
    std::size_t at_ = 0;
};

void send(int to, int tag, const Writer& message) {
    MPI_Send(message.bytes().data(), static_cast<int>(message.bytes().size()), MPI_BYTE, to, tag,
             MPI_COMM_WORLD);
}

struct Message {
    int from = 0, tag = 0;
    std::vector<char> bytes;
};

std::optional<Message> poll(int source) {
    int flag = 0;
    MPI_Status status;
    MPI_Iprobe(source, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
    if (flag == 0) return std::nullopt;
    int count = 0;
    MPI_Get_count(&status, MPI_BYTE, &count);
    Message m;
    m.from = status.MPI_SOURCE;
    m.tag = status.MPI_TAG;
    m.bytes.resize(static_cast<std::size_t>(count));
    MPI_Recv(m.bytes.data(), count, MPI_BYTE, m.from, m.tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    return m;
}

Writer resultMessage(std::uint64_t job, const std::vector<std::size_t>& cells,
                     const std::vector<std::string>& payloads) {
    Writer w;
    w.number(job);
    w.number(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) {
        w.number(cells[k]);
        w.text(k < payloads.size() ? payloads[k] : std::string());
    }
    return w;
}

// Rank 0's view of the other ranks, kept across jobs.
struct Workers {
    std::vector<bool> ready;           // has no chunk and may get one
    std::vector<bool> outstanding;     // has a chunk of the current job
    std::vector<std::uint64_t> knows;  // the last job whose text it was sent
    std::uint64_t lastJob = 0;
    bool unanswered = false;  // a worker kept a chunk past the grace after a cancel
};

Workers& workers() {
    static Workers w;
    return w;
}

MpiJobs& jobs() {
    static MpiJobs j;
    return j;
}

bool distribute(const std::string& job, std::size_t cellCount, std::size_t chunkCells,
                const ChunkRunner& run, const CellSink& sink, const std::atomic<bool>& cancel,
                std::string& error) {
    Workers& w = workers();
    const std::uint64_t id = ++w.lastJob;
    if (chunkCells == 0) chunkCells = 1;
    std::deque<std::vector<std::size_t>> chunks;
    for (std::size_t first = 0; first < cellCount; first += chunkCells) {
        std::vector<std::size_t> cells;
        for (std::size_t k = first; k < cellCount && k < first + chunkCells; ++k) {
            cells.push_back(k);
        }
        chunks.push_back(std::move(cells));
    }
    // Rank 0 computes too, on a thread of its own; this thread only talks to MPI.
    std::mutex mutex;
    std::deque<std::pair<std::vector<std::size_t>, std::vector<std::string>>> localDone;
    bool localFinished = false;
    auto takeChunk = [&]() -> std::optional<std::vector<std::size_t>> {
        const std::lock_guard<std::mutex> lock(mutex);
        if (chunks.empty() || cancel.load()) return std::nullopt;
        std::vector<std::size_t> cells = std::move(chunks.front());
        chunks.pop_front();
        return cells;
    };
    std::thread local([&] {
        while (const auto cells = takeChunk()) {
            std::vector<std::string> payloads = run(job, *cells);
            const std::lock_guard<std::mutex> lock(mutex);
            localDone.emplace_back(*cells, std::move(payloads));
        }
        const std::lock_guard<std::mutex> lock(mutex);
        localFinished = true;
    });

    auto deliver = [&](const std::vector<std::size_t>& cells,
                       const std::vector<std::string>& payloads) {
        for (std::size_t k = 0; k < cells.size() && k < payloads.size(); ++k) {
            sink(cells[k], payloads[k]);
        }
    };
    std::optional<std::chrono::steady_clock::time_point> cancelledAt;
    for (;;) {
        bool busy = false;
        for (int r = 1; r < jobs().size; ++r) {
            if (!w.ready[static_cast<std::size_t>(r)]) continue;
            const auto cells = takeChunk();
            if (!cells) break;
            Writer chunk;
            chunk.number(id);
            chunk.text(w.knows[static_cast<std::size_t>(r)] == id ? std::string() : job);
            chunk.number(cells->size());
            for (std::size_t c : *cells) chunk.number(c);
            send(r, kTagChunk, chunk);
            w.knows[static_cast<std::size_t>(r)] = id;
            w.ready[static_cast<std::size_t>(r)] = false;
            w.outstanding[static_cast<std::size_t>(r)] = true;
            busy = true;
        }
        while (const auto m = poll(MPI_ANY_SOURCE)) {
            busy = true;
            if (m->tag != kTagResult) continue;
            Reader r(m->bytes);
            const std::uint64_t jobOf = r.number();
            const std::uint64_t count = r.number();
            std::vector<std::size_t> cells;
            std::vector<std::string> payloads;
            for (std::uint64_t k = 0; k < count; ++k) {
                cells.push_back(static_cast<std::size_t>(r.number()));
                payloads.push_back(r.text());
            }
            const auto from = static_cast<std::size_t>(m->from);
            w.ready[from] = true;
            w.outstanding[from] = false;
            if (jobOf == id) deliver(cells, payloads);
        }
        std::deque<std::pair<std::vector<std::size_t>, std::vector<std::string>>> done;
        bool localOver = false;
        {
            const std::lock_guard<std::mutex> lock(mutex);
            done.swap(localDone);
            localOver = localFinished;
        }
        for (const auto& [cells, payloads] : done) deliver(cells, payloads);
        bool anyOutstanding = false;
        for (int r = 1; r < jobs().size; ++r) {
            anyOutstanding = anyOutstanding || w.outstanding[static_cast<std::size_t>(r)];
        }
        bool chunksLeft = false;
        {
            const std::lock_guard<std::mutex> lock(mutex);
            chunksLeft = !chunks.empty() && !cancel.load();
        }
        if (localOver && done.empty() && !anyOutstanding && !chunksLeft) break;
        if (cancel.load() && !cancelledAt) cancelledAt = std::chrono::steady_clock::now();
        if (cancelledAt && localOver &&
            std::chrono::steady_clock::now() - *cancelledAt > kCancelGrace) {
            // A rank that died keeps its chunk for ever: its cells stay unreported.
            // Such a rank is given up for the rest of the run: no later job waits for it.
            for (int r = 1; r < jobs().size; ++r) {
                if (w.outstanding[static_cast<std::size_t>(r)]) {
                    error = "rank " + std::to_string(r) + " did not return its cells";
                    w.outstanding[static_cast<std::size_t>(r)] = false;
                    w.unanswered = true;
                }
            }
            local.join();
            return false;
        }
        if (!busy) std::this_thread::sleep_for(kPollPause);
    }
    local.join();
    return true;
}

void serve(const ChunkRunner& run) {
    std::vector<std::string> known;  // the texts of the jobs, by id − 1
    send(0, kTagResult, resultMessage(0, {}, {}));
    for (;;) {
        const std::optional<Message> m = poll(0);
        if (!m) {
            std::this_thread::sleep_for(kPollPause);
            continue;
        }
        if (m->tag == kTagStop) return;
        if (m->tag != kTagChunk) continue;
        Reader r(m->bytes);
        const std::uint64_t id = r.number();
        std::string text = r.text();
        if (known.size() < id) known.resize(static_cast<std::size_t>(id));
        if (!text.empty()) known[static_cast<std::size_t>(id - 1)] = std::move(text);
        const std::uint64_t count = r.number();
        std::vector<std::size_t> cells;
        for (std::uint64_t k = 0; k < count; ++k)
            cells.push_back(static_cast<std::size_t>(r.number()));
        const std::vector<std::string> payloads =
            run(known[static_cast<std::size_t>(id - 1)], cells);
        send(0, kTagResult, resultMessage(id, cells, payloads));
    }
}

void finish(int exitCode) {
    if (jobs().rank == 0) {
        if (workers().unanswered) MPI_Abort(MPI_COMM_WORLD, exitCode);
        for (int r = 1; r < jobs().size; ++r) send(r, kTagStop, Writer());
    }
    MPI_Finalize();
}

}  // namespace

extern "C" __attribute__((visibility("default"))) const MpiJobs* chainlab_mpi_jobs() {
    int provided = 0;
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
    MpiJobs& j = jobs();
    MPI_Comm_rank(MPI_COMM_WORLD, &j.rank);
    MPI_Comm_size(MPI_COMM_WORLD, &j.size);
    MPI_Comm local;
    MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, j.rank, MPI_INFO_NULL, &local);
    MPI_Comm_size(local, &j.localSize);
    MPI_Comm_free(&local);
    j.distribute = distribute;
    j.serve = serve;
    j.finish = finish;
    Workers& w = workers();
    const auto ranks = static_cast<std::size_t>(j.size);
    w.ready.assign(ranks, false);
    w.outstanding.assign(ranks, false);
    w.knows.assign(ranks, 0);
    return &j;
}

}  // namespace chainlab::cli
