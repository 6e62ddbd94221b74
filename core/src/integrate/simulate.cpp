// The Simulator (simulate.hpp) and the engines that makeEngine (engine_factory.hpp) builds for
// it and for the window-only runs: DOP853 on the inline kernel (n fixed for n ≤ 4, the long
// chains' kernels compiled per instruction set) and odeint's steppers, each behind AnyEngine
// (any_engine.hpp), whose loops are instantiated here for every observer; the Simulator's own
// observer, TraceWriter, fills the trace chunks.
#include "chainlab/integrate/simulate.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <optional>

#include <boost/numeric/odeint.hpp>

#include "chainlab/model/dynamics.hpp"
#include "integrate/any_engine.hpp"
#include "integrate/chunk_pool.hpp"
#include "integrate/dense_engine.hpp"
#include "integrate/engine_factory.hpp"
#include "integrate/exciter_sampler.hpp"
#include "integrate/grid_sampler.hpp"
#include "integrate/simd_clones.hpp"
#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/dop853.hpp"
#include "integrate/steppers/dop853_chain.hpp"
#include "integrate/steppers/rosenbrock_tridiagonal.hpp"
#include "integrate/window_writer.hpp"

namespace chainlab {

namespace odeint = boost::numeric::odeint;

const char* runStatusName(RunStatus status) {
    switch (status) {
        case RunStatus::Finished:
            return "finished";
        case RunStatus::Cancelled:
            return "cancelled";
        case RunStatus::Failed:
            return "failed";
    }
    return "failed";
}

CHAINLAB_CLONES("avx512f", "avx2", "default")
bool detail::allFiniteLong(const double* y, std::size_t size) {
    int finite = 1;
#pragma omp simd reduction(& : finite)
    for (std::size_t i = 0; i < size; ++i) finite &= std::fabs(y[i]) <= DBL_MAX;  // NaN: false
    return finite != 0;
}

namespace {

using VectorState = std::vector<double>;

// The systems hold a pointer so that odeint's copies all count into one ChainDynamics.
struct ExplicitSystem {
    const ChainDynamics* dynamics;
    void operator()(const VectorState& y, VectorState& dydt, double tau) const {
        dynamics->rhs(y.data(), dydt.data(), tau);
    }
};
// The explicit fast path: DOP853 on the inline kernel (steppers/dop853_chain.hpp), with n fixed
// at compile time for short chains (maps run thousands of n = 3 integrations).
using detail::KernelSystem;

// Long chains (n > 4, run-time n): the stepper's loops over components compiled also for AVX2
// and AVX-512 (simd_clones.hpp); the 8-wide clones only for long loops (n ≥ 64: for n = 10 the
// remainders of 8-wide loops cost more than they gain). At -O3 also in the default -O2 build
// (the rounding is the same: no -ffast-math).
constexpr std::size_t kWideFrom = 64;
// The stages in a wavefront over blocks of oscillators (Dop853Dense::setBlock) for chains whose
// 12 stage vectors (192 bytes per oscillator) outgrow a core's L2 cache: a block's stay in it.
constexpr std::size_t kBlockFrom = 4096, kBlockOscillators = 2048;
CHAINLAB_CLONES("avx2", "default")
std::pair<double, double> stepLong(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system) {
    return stepper.do_step(system);
}
CHAINLAB_CLONES("avx512f", "avx2", "default")
std::pair<double, double> stepWide(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system) {
    return stepper.do_step(system);
}
CHAINLAB_CLONES("avx2", "default")
void stateAtLong(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system, double tau, double* y) {
    stepper.prepareDenseWith(system);
    stepper.calc_state(tau, y);
}
CHAINLAB_CLONES("avx512f", "avx2", "default")
void stateAtWide(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system, double tau, double* y) {
    stepper.prepareDenseWith(system);
    stepper.calc_state(tau, y);
}
CHAINLAB_CLONES("avx2", "default")
void positionsAtLong(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system, double tau,
                     double* y, std::size_t n) {
    stepper.prepareDenseWith(system, n);
    stepper.calcComponents(tau, y, n);
}
CHAINLAB_CLONES("avx512f", "avx2", "default")
void positionsAtWide(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system, double tau,
                     double* y, std::size_t n) {
    stepper.prepareDenseWith(system, n);
    stepper.calcComponents(tau, y, n);
}

CHAINLAB_CLONES("avx2", "default")
void positionsBatchLong(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system,
                        const double* taus, std::size_t count, double* out, std::size_t stride,
                        std::size_t n) {
    stepper.prepareDenseWith(system, n);
    stepper.calcComponentsAt(taus, count, out, stride, n);
}
CHAINLAB_CLONES("avx512f", "avx2", "default")
void positionsBatchWide(detail::Dop853Dense<0>& stepper, KernelSystem<0>& system,
                        const double* taus, std::size_t count, double* out, std::size_t stride,
                        std::size_t n) {
    stepper.prepareDenseWith(system, n);
    stepper.calcComponentsAt(taus, count, out, stride, n);
}

// A short chain's trace samples of a step: the dense output's stages and coefficients inlined
// (a call per stage costs as much as its arithmetic), the samples vectorised over their times.
template <std::size_t N>
CHAINLAB_CLONES("avx512f", "avx2", "default")
void statesBatchShort(detail::Dop853Dense<2 * N>& stepper, KernelSystem<N>& system,
                      const double* taus, std::size_t count, double* x, double* v) {
    stepper.prepareDenseWith(system);
    stepper.calcRowsAt(taus, count, x, v);
}

// The long chains' kernels at one vector width, chosen once, when the engine is built.
struct LongChainKernels {
    std::pair<double, double> (*step)(detail::Dop853Dense<0>&, KernelSystem<0>&);
    void (*stateAt)(detail::Dop853Dense<0>&, KernelSystem<0>&, double tau, double* y);
    void (*positionsAt)(detail::Dop853Dense<0>&, KernelSystem<0>&, double tau, double* y,
                        std::size_t n);
    // Null: the samples one by one (see Dop853Engine::positionsBatch).
    void (*positionsBatch)(detail::Dop853Dense<0>&, KernelSystem<0>&, const double* taus,
                           std::size_t count, double* out, std::size_t stride, std::size_t n);
};
const LongChainKernels kNarrowKernels{stepLong, stateAtLong, positionsAtLong, positionsBatchLong};
const LongChainKernels kWideKernels{stepWide, stateAtWide, positionsAtWide, nullptr};
const LongChainKernels kWavefrontKernels{stepWide, stateAtWide, positionsAtWide,
                                         positionsBatchWide};

// A concrete engine (dense_engine.hpp): its members are not virtual, the sampler's loop is
// instantiated on it (EngineOf in makeEngine).
template <std::size_t N>
class Dop853Engine {
  public:
    Dop853Engine(const ChainDynamics& dynamics, const RunSettings& run, double maxStep,
                 std::uint64_t* count)
        : stepper_(run.atol, run.rtol, maxStep),
          system_{detail::ChainKernel(dynamics), count},
          out_(dynamics.stateSize()),
          end_(dynamics.stateSize()),
          tauEnd_(run.tauEnd) {
        stepper_.bind(&system_);
        const std::size_t n = dynamics.size();
        if (n >= kBlockFrom) stepper_.setBlock(kBlockOscillators);
        kernels_ = n >= kBlockFrom  ? &kWavefrontKernels
                   : n >= kWideFrom ? &kWideKernels
                                    : &kNarrowKernels;
    }
    void initialize(const double* y, double tau, double dt) {
        VectorState y0(y, y + out_.size());
        stepper_.initialize(y0, tau, dt);
        endStep_ = {NAN, NAN};
    }
    CHAINLAB_O3 std::pair<double, double> step() {
        if constexpr (N == 0) {
            return kernels_->step(stepper_, system_);
        } else {
            return stepper_.do_step(system_);
        }
    }
    // The end of the run as a step of its own (where the peers land), not the interpolant,
    // whose error is an order of magnitude above the step's; the SIMD lanes of maps end with
    // the same step, bit for bit.
    void stateAt(double tau, double* y) {
        if (tau == tauEnd_) {
            // Once per step (a grid sample at τ_end, then the end state).
            const std::pair<double, double> step(stepper_.previous_time(), stepper_.current_time());
            if (step != endStep_) {
                stepper_.exactStateAt(tau, end_);
                endStep_ = step;
            }
            std::copy(end_.begin(), end_.end(), y);
        } else if constexpr (N == 0) {
            kernels_->stateAt(stepper_, system_, tau, y);
        } else {
            stepper_.calc_state(tau, y);
        }
    }
    // The window's samples: the dense output of the positions only (its coefficients too).
    void positionsAt(double tau, double* y) {
        if (tau == tauEnd_) {
            stateAt(tau, y);
        } else if constexpr (N == 0) {
            kernels_->positionsAt(stepper_, system_, tau, y, out_.size() / 2);
        } else {
            stepper_.prepareDenseWith(system_, N);
            stepper_.calcComponents(tau, y, N);
        }
    }
    // Short chains, where the cost per sample is the calls, not the values, and chains of the
    // wavefront, whose coefficients outgrow the cache: a sample by itself would read them all
    // again from memory. Between the two the sample-by-sample staging (ColumnWriter: whole
    // cache lines per column) is faster.
    bool positionsBatch(const double* taus, std::size_t count, double* out, std::size_t stride) {
        if (!offersBatches()) return false;
        if (count == 0 || taus[count - 1] == tauEnd_) return false;  // the exact end step
        if constexpr (N == 0) {
            kernels_->positionsBatch(stepper_, system_, taus, count, out, stride, out_.size() / 2);
        } else {
            stepper_.prepareDenseWith(system_, N);
            stepper_.calcComponentsAt(taus, count, out, stride, N);
        }
        return true;
    }
    bool offersBatches() const { return N > 0 || kernels_->positionsBatch != nullptr; }
    // The trace's samples of a step at once for the shortest chains, where a sample's cost is
    // the calls around it rather than its values.
    bool statesBatch(const double* taus, std::size_t count, double* x, double* v) {
        if constexpr (N == 0) {
            static_cast<void>(taus), static_cast<void>(count), static_cast<void>(x);
            static_cast<void>(v);
            return false;
        } else {
            if (count == 0 || taus[count - 1] == tauEnd_) return false;  // the exact end step
            statesBatchShort<N>(stepper_, system_, taus, count, x, v);
            return true;
        }
    }
    bool offersStateBatches() const { return N > 0; }
    void denseFrom(double tau) { stepper_.setDenseFrom(tau); }
    const double* currentState() const { return stepper_.current_state().data(); }
    double currentTime() const { return stepper_.current_time(); }
    double currentStep() const { return stepper_.current_time_step(); }
    std::size_t stateSize() const { return out_.size(); }

  private:
    detail::Dop853Dense<2 * N> stepper_;
    KernelSystem<N> system_;
    VectorState out_, end_;  // end_: the state at τ_end, exact, of the step endStep_
    double tauEnd_;
    const LongChainKernels* kernels_;  // n > 4: the vector width of the chain's length
    std::pair<double, double> endStep_{NAN, NAN};
};

using TridiagonalDense = odeint::rosenbrock4_dense_output<
    odeint::rosenbrock4_controller<detail::TridiagonalRosenbrock4>>;

}  // namespace

namespace detail {

// The Simulator's observer: the samples into trace chunks from the pool, each full chunk to the
// sink, the last sample into the Simulator's state (once a slice, in finish).
class TraceWriter {
  public:
    TraceWriter(ChunkPool& pool, std::size_t n, std::size_t chunkSamples, const ChunkSink& sink,
                const ExciterSampler& exciter, std::vector<double>& state, double& tau)
        : pool_(pool),
          n_(n),
          chunkSamples_(chunkSamples),
          sink_(sink),
          exciter_(exciter),
          state_(state),
          tau_(tau) {
        startChunk();
    }

    void operator()(double tau, const double* y) {
        chunk_->tau.push_back(tau);
        chunk_->x0.push_back(exciter_(tau));
        chunk_->X.insert(chunk_->X.end(), y, y + n_);
        chunk_->V.insert(chunk_->V.end(), y + n_, y + 2 * n_);
        last_ = y;  // copied into the state once, in finish (not per sample)
        tau_ = tau;
        if (chunk_->samples() >= chunkSamples_) flush();
    }
    // The samples of a step at once, straight into the chunk's rows, while they fit into it.
    template <class Engine>
    bool batch(Engine& engine, std::int64_t first, const double* taus, std::size_t count) {
        const std::size_t row = chunk_->samples();
        if (row + count > chunkSamples_) return false;  // one by one up to the chunk's end
        chunk_->X.resize((row + count) * n_);
        chunk_->V.resize((row + count) * n_);
        if (!engine.statesBatch(taus, count, chunk_->X.data() + row * n_,
                                chunk_->V.data() + row * n_)) {
            chunk_->X.resize(row * n_);
            chunk_->V.resize(row * n_);
            return false;
        }
        chunk_->tau.insert(chunk_->tau.end(), taus, taus + count);
        chunk_->x0.resize(row + count);
        exciter_.onGrid(first, count, chunk_->x0.data() + row);
        const std::size_t lastRow = (row + count - 1) * n_;
        std::copy_n(chunk_->X.data() + lastRow, n_, state_.data());
        std::copy_n(chunk_->V.data() + lastRow, n_, state_.data() + n_);
        last_ = state_.data();
        tau_ = taus[count - 1];
        if (chunk_->samples() >= chunkSamples_) flush();
        return true;
    }
    // The last sample into the state, the open chunk to the sink.
    void finish() {
        if (last_ != nullptr && last_ != state_.data()) {
            std::copy(last_, last_ + 2 * n_, state_.begin());
        }
        flush();
    }

  private:
    void startChunk() {
        chunk_.reset();  // back to the pool first when the sink has released it already
        chunk_ = pool_.acquire(n_, chunkSamples_);
    }
    void flush() {
        if (chunk_->samples() > 0 && sink_) sink_(chunk_);
        startChunk();
    }
    ChunkPool& pool_;
    std::size_t n_, chunkSamples_;
    const ChunkSink& sink_;
    ExciterSampler exciter_;
    std::vector<double>& state_;
    double& tau_;
    std::shared_ptr<TraceChunk> chunk_;
    const double* last_ = nullptr;
};

template <class Engine>
GridResult sampleSlice(Engine& engine, GridPosition& grid, double tauTarget, TraceWriter& trace,
                       const std::atomic<bool>* cancel, std::vector<double>& scratch) {
    return sampleOnGridInto(engine, grid, tauTarget, trace, cancel, scratch, false,
                            engine.offersStateBatches());
}

}  // namespace detail

std::unique_ptr<detail::AnyEngine> detail::makeEngine(Method method, const ChainDynamics* dynamics,
                                                      const RunSettings& run, double maxStep,
                                                      EvaluationCounters& counters,
                                                      ChainKernel& kernel) {
    const std::size_t size = dynamics->stateSize();
    if (method == Method::Rosenbrock4) {
        kernel = detail::ChainKernel(*dynamics);
        TridiagonalDense stepper(odeint::rosenbrock4_controller<detail::TridiagonalRosenbrock4>(
            run.atol, run.rtol, maxStep));
        detail::TridiagonalRosenbrock4::System system{&kernel, &counters.rhs, &counters.jacobian};
        return std::make_unique<detail::EngineOf<detail::OdeintDenseEngine<
            TridiagonalDense, VectorState, detail::TridiagonalRosenbrock4::System>>>(stepper,
                                                                                     system, size);
    }
    if (method == Method::Dop853) {
        switch (dynamics->size()) {
            case 1:
                return std::make_unique<detail::EngineOf<Dop853Engine<1>>>(*dynamics, run, maxStep,
                                                                           &counters.rhs);
            case 2:
                return std::make_unique<detail::EngineOf<Dop853Engine<2>>>(*dynamics, run, maxStep,
                                                                           &counters.rhs);
            case 3:
                return std::make_unique<detail::EngineOf<Dop853Engine<3>>>(*dynamics, run, maxStep,
                                                                           &counters.rhs);
            case 4:
                return std::make_unique<detail::EngineOf<Dop853Engine<4>>>(*dynamics, run, maxStep,
                                                                           &counters.rhs);
            default:
                return std::make_unique<detail::EngineOf<Dop853Engine<0>>>(*dynamics, run, maxStep,
                                                                           &counters.rhs);
        }
    }
    // Dopri5: odeint's own stepper on ChainDynamics, the reference path of the equivalence test.
    auto stepper = odeint::make_dense_output(run.atol, run.rtol, maxStep,
                                             odeint::runge_kutta_dopri5<VectorState>());
    return std::make_unique<detail::EngineOf<
        detail::OdeintDenseEngine<decltype(stepper), VectorState, ExplicitSystem>>>(
        stepper, ExplicitSystem{dynamics}, size);
}

namespace {

std::string joinProblems(const std::vector<Problem>& problems) {
    std::string text = "invalid scenario:";
    for (const Problem& p : problems) text += " " + toString(p) + ";";
    return text;
}

}  // namespace

struct Simulator::Impl {
    Scenario scenario;
    std::vector<Problem> problems;
    Chain chain;
    Excitation excitation;
    Friction friction;
    Method method = Method::Dopri5;
    std::size_t chunkSamples = 4096;

    std::optional<ChainDynamics> dynamics;
    std::unique_ptr<detail::AnyEngine> engine;
    bool engineNeedsInit = true;
    detail::GridPosition grid;
    std::vector<double> state;  // at the last delivered sample
    double tau = 0.0;
    SolverStats stats;
    std::uint64_t rhsBefore = 0, jacobianBefore = 0;  // counts of replaced dynamics
    // Evaluations by the fast paths (not counted by ChainDynamics).
    detail::EvaluationCounters kernelCounts;
    detail::ChunkPool chunkPool{4};  // delivered chunks come back here once released
    detail::ChainKernel kernel;      // the Rosenbrock system points at it

    void rebuildDynamics() {
        if (dynamics) {
            rhsBefore += dynamics->rhsEvaluations();
            jacobianBefore += dynamics->jacobianEvaluations();
        }
        dynamics.emplace(chain, excitation, friction);
        engineNeedsInit = true;
    }

    // A new engine when the dynamics changed: it restarts from the last delivered sample, so
    // live changes apply from there.
    void prepareEngine() {
        if (!engineNeedsInit && engine) return;
        engine = detail::makeEngine(method, &*dynamics, scenario.run, excitation.period() / 4.0,
                                    kernelCounts, kernel);
        engine->initialize(state.data(), tau, grid.h / 16.0);
        engineNeedsInit = false;
    }

    void updateStats() {
        stats.rhsEvaluations =
            rhsBefore + kernelCounts.rhs + (dynamics ? dynamics->rhsEvaluations() : 0);
        stats.jacobianEvaluations = jacobianBefore + kernelCounts.jacobian +
                                    (dynamics ? dynamics->jacobianEvaluations() : 0);
    }
};

Simulator::Simulator(const Scenario& scenario, std::size_t chunkSamples)
    : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    s.scenario = scenario;
    s.problems = validate(scenario);
    s.chunkSamples = std::max<std::size_t>(1, chunkSamples);
    // At most ~4 MiB per chunk: a 4096-sample chunk of n = 1000 would be 65 MB of new pages,
    // each a page fault, whereas small chunks reuse the memory the sink has released. Long chains
    // get more, smaller chunks (the GUI asks for 2 MiB ones anyway).
    const std::size_t bytesPerSample =
        sizeof(double) * (2 + 2 * std::max<std::size_t>(1, scenario.size()));
    s.chunkSamples =
        std::min(s.chunkSamples, std::max<std::size_t>(16, (4u << 20) / bytesPerSample));
    if (!s.problems.empty()) return;
    s.chain = scenario.buildChain();
    s.excitation = scenario.excitation;
    s.friction = scenario.friction;
    s.method = scenario.resolvedMethod();
    s.stats.method = s.method;
    s.grid.h = scenario.excitation.period() / scenario.run.samplesPerPeriod;
    const std::size_t n = s.chain.size();
    s.state = scenario.initialState();
    s.state.resize(2 * n, 0.0);
    s.rebuildDynamics();
}

Simulator::~Simulator() = default;

double Simulator::tau() const {
    return impl_->tau;
}
double Simulator::gridStep() const {
    return impl_->grid.h;
}
std::size_t Simulator::size() const {
    return impl_->chain.size();
}
const std::vector<double>& Simulator::state() const {
    return impl_->state;
}
const Excitation& Simulator::excitation() const {
    return impl_->excitation;
}
const Chain& Simulator::chain() const {
    return impl_->chain;
}
const Friction& Simulator::friction() const {
    return impl_->friction;
}
SolverStats Simulator::stats() const {
    impl_->updateStats();
    return impl_->stats;
}

void Simulator::setExcitation(double a0, double Omega) {
    Impl& s = *impl_;
    // Keep Ω τ + phase continuous at the switch time, so X_0 does not jump.
    const double phase = s.excitation.phase + (s.excitation.Omega - Omega) * s.tau;
    s.excitation.a0 = a0;
    s.excitation.Omega = Omega;
    s.excitation.phase = std::remainder(phase, 2.0 * M_PI);
    s.rebuildDynamics();
}

void Simulator::setChain(const Chain& chain) {
    if (chain.size() != impl_->chain.size()) return;  // n changes need a new Simulator
    impl_->chain = chain;
    impl_->rebuildDynamics();
}

void Simulator::setFriction(const Friction& friction) {
    Impl& s = *impl_;
    s.friction = friction;
    // A stiff friction law needs the implicit method unless the user chose one explicitly.
    if (s.scenario.run.method == Method::Automatic) {
        s.method = friction.enabled ? Method::Rosenbrock4 : Method::Dop853;
        s.stats.method = s.method;
    }
    s.rebuildDynamics();
}

RunOutcome Simulator::advanceTo(double tauTarget, const ChunkSink& sink,
                                const std::atomic<bool>* cancel) {
    Impl& s = *impl_;
    RunOutcome outcome;
    if (!s.problems.empty()) {
        outcome.status = RunStatus::Failed;
        outcome.message = joinProblems(s.problems);
        return outcome;
    }
    detail::TraceWriter trace(s.chunkPool, s.chain.size(), s.chunkSamples, sink,
                              detail::ExciterSampler(s.excitation, s.grid.h), s.state, s.tau);
    if (s.grid.nextSample == 0) {
        trace(0.0, s.state.data());
        s.grid.nextSample = 1;
    }
    s.prepareEngine();
    const detail::GridResult result = s.engine->sample(s.grid, tauTarget, trace, cancel);
    trace.finish();
    s.stats.steps += result.steps;
    s.updateStats();
    outcome.status = result.status;
    outcome.message = result.message;
    outcome.tau = s.tau;
    outcome.stats = s.stats;
    return outcome;
}

bool Simulator::stateAt(double tauWanted, std::vector<double>& y) {
    Impl& s = *impl_;
    if (!s.problems.empty() || !(tauWanted >= s.tau) || tauWanted >= s.tau + s.grid.h) return false;
    if (tauWanted == s.tau) {  // held: before the first step the engine has no dense output
        y = s.state;
        return true;
    }
    s.prepareEngine();
    y.resize(s.state.size());
    const detail::GridResult result = s.engine->stateAt(tauWanted, y.data(), nullptr);
    s.stats.steps += result.steps;
    return result.status == RunStatus::Finished;
}

RunOutcome Simulator::skipTo(double tauTarget, std::vector<double>& y,
                             const std::atomic<bool>* cancel) {
    Impl& s = *impl_;
    RunOutcome outcome;
    outcome.tau = s.tau;
    if (!s.problems.empty()) {
        outcome.status = RunStatus::Failed;
        outcome.message = joinProblems(s.problems);
        return outcome;
    }
    if (!(tauTarget >= s.tau) || !std::isfinite(tauTarget)) {
        outcome.status = RunStatus::Failed;
        outcome.message = "cannot skip back from τ = " + std::to_string(s.tau);
        return outcome;
    }
    y = s.state;
    if (tauTarget > s.tau) {
        s.prepareEngine();
        const detail::GridResult result = s.engine->stateAt(tauTarget, y.data(), cancel);
        s.stats.steps += result.steps;
        outcome.status = result.status;
        outcome.message = result.message;
        if (result.status != RunStatus::Finished) {
            s.updateStats();
            outcome.stats = s.stats;
            return outcome;
        }
        s.tau = tauTarget;
        s.state = y;
        s.grid.nextSample = static_cast<std::int64_t>(std::floor(tauTarget / s.grid.h)) + 1;
        while (s.grid.tau() <= tauTarget) ++s.grid.nextSample;
    }
    s.updateStats();
    outcome.tau = s.tau;
    outcome.stats = s.stats;
    return outcome;
}

RunOutcome simulate(const Scenario& scenario, const ChunkSink& sink,
                    const std::atomic<bool>* cancel) {
    Simulator simulator(scenario);
    return simulator.advanceTo(scenario.run.tauEnd, sink, cancel);
}

}  // namespace chainlab
