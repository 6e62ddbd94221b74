#include "chainlab/integrate/simulate.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <optional>

#include <boost/numeric/odeint.hpp>

#include "chainlab/model/dynamics.hpp"
#include "integrate/chunk_pool.hpp"
#include "integrate/engine_factory.hpp"
#include "integrate/exciter_sampler.hpp"
#include "integrate/grid_sampler.hpp"
#include "integrate/simd_clones.hpp"
#include "integrate/steppers/chain_kernel.hpp"
#include "integrate/steppers/dop853.hpp"
#include "integrate/steppers/dop853_chain.hpp"
#include "integrate/steppers/rosenbrock_tridiagonal.hpp"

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

template <std::size_t N>
class Dop853Engine final : public detail::DenseEngine {
  public:
    Dop853Engine(const ChainDynamics& dynamics, const RunSettings& run, double maxStep,
                 std::uint64_t* count)
        : stepper_(run.atol, run.rtol, maxStep),
          system_{detail::ChainKernel(dynamics), count},
          out_(dynamics.stateSize()),
          end_(dynamics.stateSize()),
          tauEnd_(run.tauEnd),
          wide_(dynamics.size() >= kWideFrom),
          blocked_(dynamics.size() >= kBlockFrom) {
        stepper_.bind(&system_);
        if (blocked_) stepper_.setBlock(kBlockOscillators);
    }
    void initialize(const double* y, double tau, double dt) override {
        VectorState y0(y, y + out_.size());
        stepper_.initialize(y0, tau, dt);
        endStep_ = {NAN, NAN};
    }
    CHAINLAB_O3 std::pair<double, double> step() override {
        if constexpr (N == 0) {
            return wide_ ? stepWide(stepper_, system_) : stepLong(stepper_, system_);
        } else {
            return stepper_.do_step(system_);
        }
    }
    // The end of the run as a step of its own (where the peers land), not the interpolant,
    // whose error is an order of magnitude above the step's; the SIMD lanes of maps end with
    // the same step, bit for bit.
    void stateAt(double tau, double* y) override {
        if (tau == tauEnd_) {
            // Once per step (a grid sample at τ_end, then the end state).
            const std::pair<double, double> step(stepper_.previous_time(), stepper_.current_time());
            if (step != endStep_) {
                stepper_.exactStateAt(tau, end_);
                endStep_ = step;
            }
            std::copy(end_.begin(), end_.end(), y);
        } else if constexpr (N == 0) {
            if (wide_) {
                stateAtWide(stepper_, system_, tau, y);
            } else {
                stateAtLong(stepper_, system_, tau, y);
            }
        } else {
            stepper_.calc_state(tau, y);
        }
    }
    // The window's samples: the dense output of the positions only (its coefficients too).
    void positionsAt(double tau, double* y) override {
        const std::size_t n = out_.size() / 2;
        if (tau == tauEnd_) {
            stateAt(tau, y);
        } else if constexpr (N == 0) {
            if (wide_) {
                positionsAtWide(stepper_, system_, tau, y, n);
            } else {
                positionsAtLong(stepper_, system_, tau, y, n);
            }
        } else {
            stepper_.prepareDenseWith(system_, N);
            stepper_.calcComponents(tau, y, N);
        }
    }
    bool positionsBatch(const double* taus, std::size_t count, double* out,
                        std::size_t stride) override {
        // Short chains, where the cost per sample is the calls, not the values, and chains of
        // the wavefront, whose coefficients outgrow the cache: a sample by itself would read
        // them all again from memory. Between the two the sample-by-sample staging
        // (ColumnWriter: whole cache lines per column) is faster.
        const std::size_t n = out_.size() / 2;
        if (wide_ && !blocked_) return false;
        if (count == 0 || taus[count - 1] == tauEnd_) return false;  // the exact end step
        if constexpr (N == 0) {
            if (blocked_) {
                positionsBatchWide(stepper_, system_, taus, count, out, stride, n);
            } else {
                positionsBatchLong(stepper_, system_, taus, count, out, stride, n);
            }
        } else {
            stepper_.prepareDenseWith(system_, N);
            stepper_.calcComponentsAt(taus, count, out, stride, N);
        }
        return true;
    }
    bool offersBatches() const override { return !wide_ || blocked_; }
    // The trace's samples of a step at once for the shortest chains, where a sample's cost is
    // the calls around it rather than its values.
    bool statesBatch(const double* taus, std::size_t count, double* x, double* v) override {
        if constexpr (N == 0) {
            static_cast<void>(taus), static_cast<void>(count), static_cast<void>(x);
            static_cast<void>(v);
            return false;
        } else {
            if (count == 0 || taus[count - 1] == tauEnd_) return false;  // the exact end step
            stepper_.prepareDenseWith(system_);
            stepper_.calcRowsAt(taus, count, x, v);
            return true;
        }
    }
    bool offersStateBatches() const override { return N > 0; }
    void denseFrom(double tau) override { stepper_.setDenseFrom(tau); }
    const double* currentState() const override { return stepper_.current_state().data(); }
    double currentTime() const override { return stepper_.current_time(); }
    double currentStep() const override { return stepper_.current_time_step(); }
    std::size_t stateSize() const override { return out_.size(); }

  private:
    detail::Dop853Dense<2 * N> stepper_;
    KernelSystem<N> system_;
    VectorState out_, end_;  // end_: the state at τ_end, exact, of the step endStep_
    double tauEnd_;
    bool wide_;     // the 8-wide clones (n ≥ kWideFrom)
    bool blocked_;  // the wavefront (n ≥ kBlockFrom)
    std::pair<double, double> endStep_{NAN, NAN};
};

using TridiagonalDense = odeint::rosenbrock4_dense_output<
    odeint::rosenbrock4_controller<detail::TridiagonalRosenbrock4>>;

}  // namespace

std::unique_ptr<detail::DenseEngine> detail::makeEngine(Method method,
                                                        const ChainDynamics* dynamics,
                                                        const RunSettings& run, double maxStep,
                                                        EvaluationCounters& counters,
                                                        ChainKernel& kernel) {
    const std::size_t size = dynamics->stateSize();
    if (method == Method::Rosenbrock4) {
        kernel = detail::ChainKernel(*dynamics);
        TridiagonalDense stepper(odeint::rosenbrock4_controller<detail::TridiagonalRosenbrock4>(
            run.atol, run.rtol, maxStep));
        detail::TridiagonalRosenbrock4::System system{&kernel, &counters.rhs, &counters.jacobian};
        return std::make_unique<detail::OdeintDenseEngine<TridiagonalDense, VectorState,
                                                          detail::TridiagonalRosenbrock4::System>>(
            stepper, system, size);
    }
    if (method == Method::Dop853) {
        switch (dynamics->size()) {
            case 1:
                return std::make_unique<Dop853Engine<1>>(*dynamics, run, maxStep, &counters.rhs);
            case 2:
                return std::make_unique<Dop853Engine<2>>(*dynamics, run, maxStep, &counters.rhs);
            case 3:
                return std::make_unique<Dop853Engine<3>>(*dynamics, run, maxStep, &counters.rhs);
            case 4:
                return std::make_unique<Dop853Engine<4>>(*dynamics, run, maxStep, &counters.rhs);
            default:
                return std::make_unique<Dop853Engine<0>>(*dynamics, run, maxStep, &counters.rhs);
        }
    }
    // Dopri5: odeint's own stepper on ChainDynamics, the reference path of the equivalence test.
    auto stepper = odeint::make_dense_output(run.atol, run.rtol, maxStep,
                                             odeint::runge_kutta_dopri5<VectorState>());
    return std::make_unique<
        detail::OdeintDenseEngine<decltype(stepper), VectorState, ExplicitSystem>>(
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
    std::unique_ptr<detail::DenseEngine> engine;
    bool engineNeedsInit = true;
    detail::GridPosition grid;
    std::vector<double> state;  // at the last delivered sample
    double tau = 0.0;
    std::vector<double> scratch;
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
    const std::size_t n = s.chain.size();
    std::shared_ptr<TraceChunk> chunk;
    auto startChunk = [&] {
        chunk.reset();  // back to the pool first when the sink has released it already
        chunk = s.chunkPool.acquire(n, s.chunkSamples);
    };
    auto flush = [&] {
        if (chunk->samples() > 0 && sink) sink(chunk);
        startChunk();
    };
    startChunk();
    const double* last = nullptr;
    detail::ExciterSampler exciter(s.excitation, s.grid.h);
    auto deliver = [&](double tau, const double* y) {
        chunk->tau.push_back(tau);
        chunk->x0.push_back(exciter(tau));
        chunk->X.insert(chunk->X.end(), y, y + n);
        chunk->V.insert(chunk->V.end(), y + n, y + 2 * n);
        last = y;  // copied into s.state once, after the loop (not per sample)
        s.tau = tau;
        if (chunk->samples() >= s.chunkSamples) flush();
    };

    // The samples of a step at once, straight into the chunk's rows, while they fit into it.
    auto batch = [&](const double* taus, std::size_t count) {
        const std::size_t row = chunk->samples();
        if (row + count > s.chunkSamples) return false;  // one by one up to the chunk's end
        chunk->X.resize((row + count) * n);
        chunk->V.resize((row + count) * n);
        if (!s.engine->statesBatch(taus, count, chunk->X.data() + row * n,
                                   chunk->V.data() + row * n)) {
            chunk->X.resize(row * n);
            chunk->V.resize(row * n);
            return false;
        }
        for (std::size_t k = 0; k < count; ++k) {
            chunk->tau.push_back(taus[k]);
            chunk->x0.push_back(exciter(taus[k]));
        }
        const std::size_t lastRow = (row + count - 1) * n;
        std::copy_n(chunk->X.data() + lastRow, n, s.state.data());
        std::copy_n(chunk->V.data() + lastRow, n, s.state.data() + n);
        last = s.state.data();
        s.tau = taus[count - 1];
        if (chunk->samples() >= s.chunkSamples) flush();
        return true;
    };

    if (s.grid.nextSample == 0) {
        deliver(0.0, s.state.data());
        s.grid.nextSample = 1;
    }
    const double maxStep = s.excitation.period() / 4.0;
    if (s.engineNeedsInit || !s.engine) {
        // Restart from the last delivered sample: live changes apply from there.
        s.engine = detail::makeEngine(s.method, &*s.dynamics, s.scenario.run, maxStep,
                                      s.kernelCounts, s.kernel);
        s.engine->initialize(s.state.data(), s.tau, s.grid.h / 16.0);
        s.engineNeedsInit = false;
    }
    const detail::GridResult result =
        detail::sampleOnGrid(*s.engine, s.grid, tauTarget, deliver, cancel, s.scratch, false,
                             s.engine->offersStateBatches() ? &batch : nullptr);
    if (last != nullptr && last != s.state.data()) std::copy(last, last + 2 * n, s.state.begin());
    flush();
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
    if (s.engineNeedsInit || !s.engine) {
        s.engine = detail::makeEngine(s.method, &*s.dynamics, s.scenario.run,
                                      s.excitation.period() / 4.0, s.kernelCounts, s.kernel);
        s.engine->initialize(s.state.data(), s.tau, s.grid.h / 16.0);
        s.engineNeedsInit = false;
    }
    y.resize(s.state.size());
    try {
        while (s.engine->currentTime() < tauWanted) {
            s.engine->step();
            ++s.stats.steps;
            if (!std::isfinite(s.engine->currentState()[0])) return false;
        }
        s.engine->stateAt(tauWanted, y.data());
    } catch (const std::exception&) {
        return false;
    }
    return true;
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
        if (s.engineNeedsInit || !s.engine) {
            s.engine = makeEngine(s.method, &*s.dynamics, s.scenario.run,
                                  s.excitation.period() / 4.0, s.kernelCounts, s.kernel);
            s.engine->initialize(s.state.data(), s.tau, s.grid.h / 16.0);
            s.engineNeedsInit = false;
        }
        // A grid whose only sample is tauTarget: the sampler's stepping and failure checks.
        detail::GridPosition target;
        target.h = tauTarget;
        target.nextSample = 1;
        auto take = [&](double, const double* state) {
            std::copy(state, state + y.size(), y.begin());
        };
        const detail::GridResult result =
            detail::sampleOnGrid(*s.engine, target, tauTarget, take, cancel, s.scratch);
        s.stats.steps += result.steps;
        outcome.status = result.status;
        outcome.message = result.message;
        if (result.status != RunStatus::Finished || target.nextSample != 2) {
            if (result.status == RunStatus::Finished) {
                outcome.status = RunStatus::Failed;
                outcome.message = "τ = " + std::to_string(tauTarget) + " not reached";
            }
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
