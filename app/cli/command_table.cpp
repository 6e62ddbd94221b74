// The commands of chainlab-cli and what each takes: the one declaration of every option, from
// which the parser, --help and the bash completion are made (command_spec.hpp).
#include <utility>

#include "commands.hpp"

namespace chainlab::cli {

namespace {

using OptionList = std::vector<OptionSpec>;

OptionList joined(std::initializer_list<OptionList> lists) {
    OptionList out;
    for (const OptionList& l : lists) out.insert(out.end(), l.begin(), l.end());
    return out;
}

// Every command that reads a scenario.
OptionList scenarioOptions() {
    return {
        {"preset", "NAME", "start from a preset (see `chainlab-cli presets`)"},
        {"scenario", "FILE",
         "start from a scenario JSON file (schema 1), a GUI session (.chainlab) or a JSON result "
         "of chainlab-cli (its provenance); - is standard input"},
        {"set", "KEY.PATH=VALUE",
         "override any scenario field, e.g. --set excitation.Omega=0.4 (without "
         "--preset/--scenario: on the basic data set)",
         "", true},
    };
}

OptionSpec threads(const std::string& what) {
    return {"threads", "N", what, "all cores"};
}

OptionSpec pngSize() {
    return {"png-size", "WxH", "the figure's size in pixels", "900x600"};
}

OptionSpec quiet() {
    return {"quiet", "", "no table on stdout"};
}

OptionSpec lyapunovPeriods(const std::string& where) {
    return {"lyapunov-periods", "N",
            "a response that is not periodic: chaotic, quasi-periodic or not settled by its "
            "largest Lyapunov exponent over N periods " +
                where,
            "0: off"};
}

// A one-parameter axis (sweep, bifurcation).
OptionList axisOptions(const std::string& parameters) {
    return {
        {"param", "NAME", "the parameter: " + parameters},
        {"from", "A", "the first value (with --to and --step)"},
        {"to", "B", "the last value"},
        {"step", "H", "the step between values"},
        {"values", "V1,V2,...", "the values, instead of --from/--to/--step"},
    };
}

// sweep and map.
OptionList sweepOptions() {
    return {
        {"omega-from", "RULE",
         "prediction: Omega of each cell from Eq. 35 (Eq. 29 mean if not uniform); fixed: the "
         "scenario's",
         "fixed"},
        {"oscillators", "LIST", "oscillators reported, e.g. 1,2,3 (last = n of each cell)", "last"},
        {"csv", "FILE",
         "one row per cell: parameter, dtau_max_<i>, r_max_<i>, amplitude_<i>, range_<i>, "
         "regime_<i> per oscillator, response, period (the cell's class), status"},
        {"json", "FILE", "definition + results (reloadable by the GUI and by --load)"},
        {"png", "FILE", "the plot (offscreen) of --plot"},
        {"plot", "QUANTITY",
         "dtau_max, r_max, amplitude, range, dtau_max_neighbour, r_max_neighbour, period (a map "
         "coloured by response period)",
         "dtau_max"},
        {"h5", "FILE",
         "the cells as HDF5 datasets (axis values, Omega, status, period; cells x oscillators: "
         "dtau_max, r_max, amplitude, ...)"},
        threads("parallel cells; progress on stderr"),
        lyapunovPeriods("continuing the cell's run"),
        {"shard", "K/N",
         "run only shard K of N (cells K-1, K-1+N, ...; needs --json; join the shards' files "
         "with `chainlab-cli merge`)"},
        {"load", "FILE", "re-plot a saved --json result (with --csv/--png), no run"},
    };
}

// section and bifurcation.
OptionList sectionOptions(const std::string& transient, const std::string& points) {
    return {
        {"transient-periods", "P", "periods integrated before the first point", transient},
        {"periods", "K", "points, one per period T = 2 pi/Omega", points},
        {"phase", "F", "the section at tau_s = F T, F in [0, 1)", "0"},
        {"tolerance", "E",
         "period-p when every point returns within E of the orbit's amplitude scale after p "
         "periods, p <= 16",
         "1e-4"},
    };
}

// basins and multistability: how a run is followed to its attractor.
OptionList attractorOptions() {
    return {
        {"periods", "N", "forcing periods a cell may run", "300"},
        {"check-every", "C", "the section points are classified every C periods", "10"},
        {"points", "K", "the last K points are classified", "32"},
        {"max-cycle", "P", "period-p attractors up to p = P", "8"},
        {"settle-tolerance", "E",
         "settled when the points return within E of their amplitude scale after p periods; "
         "the cell stops there",
         "1e-4"},
        {"match-tolerance", "M",
         "two cells reach one attractor when their cycles agree within M of the amplitude "
         "scale, over every shift of the cycle",
         "1e-2"},
        {"divergence-bound", "B", "diverged when |X_i| or |V_i|/Omega exceeds B", "1e4"},
        {"extrapolation-tolerance", "X",
         "settled on a fixed point extrapolated from the last points once it moves by < X of "
         "the scale over 3 checks and the points close in on it (0: the points alone)",
         "1e-3"},
    };
}

// The shooting of a periodic orbit (floquet, continue --method orbit).
OptionList shootingOptions() {
    return {
        {"periods", "K", "the orbit's period K T (2 for a 1/2 subharmonic)", "1"},
        {"segments", "M", "multiple shooting with M segments (1: single shooting)", "1"},
        {"tolerance", "E", "Newton stops at matching error <= E max(1, |x|)", "1e-10"},
        {"rtol", "R", "the period map's relative integration tolerance", "1e-11"},
        {"atol", "A", "the period map's absolute integration tolerance", "1e-12"},
        threads("parallel segments and tangent columns"),
        {"state", "X1,..,Xn,V1,..,Vn", "the guess: the state at tau = 0 mod T"},
    };
}

std::vector<Command> table() {
    std::vector<Command> t;
    t.push_back(
        {{"simulate",
          "integrate the full equations of motion (Eq. 7) and analyse the steady state",
          {},
          joined({scenarioOptions(),
                  {
                      {"csv", "FILE", "trace, columns tau,X0,X1..Xn,V1..Vn (streamed)"},
                      {"h5", "FILE",
                       "the same trace as HDF5: datasets tau, X0, X, V (chunked, compressed), "
                       "attributes scenario, chainlab_version"},
                      {"json", "FILE",
                       "summary: per oscillator amplitude, harmonic_amplitude, dtau_max, r_max "
                       "(vs X0 and neighbour), regime; solver stats; transmission: "
                       "penetration_depth (e-folding length in oscillators of the amplitude "
                       "along the chain)"},
                      {"png", "FILE", "transmission: amplitude of X_i against i (log), the fit"},
                      pngSize(),
                      {"quiet", "", "no summary table on stdout"},
                  }}),
          ""},
         simulateCommand});
    t.push_back({{"slowflow",
                  "integrate the averaged slow-flow equations (Eqs. 18-19)",
                  {},
                  joined({scenarioOptions(),
                          {
                              {"csv", "FILE", "columns tau,a1..an,phi1..phin"},
                              {"error-csv", "FILE",
                               "averaging error e_i = X_i - a_i cos(Omega tau + phi_i) (Eq. 21)"},
                              quiet(),
                          }}),
                  ""},
                 slowFlowCommand});
    t.push_back({{"modes",
                  "natural frequencies, mode shapes and synchronisation predictions (JSON)",
                  {},
                  joined({scenarioOptions(),
                          {
                              {"json", "FILE", "the document", "stdout"},
                              {"shapes", "", "mode shapes also for n > 2000 (n x n numbers)"},
                          }}),
                  ""},
                 modesCommand});
    t.push_back({{"response",
                  "linear damped steady-state amplitudes versus Omega (CSV, Fig. 5)",
                  {},
                  joined({scenarioOptions(),
                          {
                              {"from", "W", "the first Omega", "0.01"},
                              {"to", "W", "the last Omega", "3"},
                              {"points", "N", "Omega values, evenly spaced", "600"},
                              {"csv", "FILE", "the amplitudes against Omega", "stdout"},
                          }}),
                  ""},
                 responseCommand});
    t.push_back(
        {{"sweep",
          "run a scenario over a range of one parameter (Figs. 9-11, 14, 16, 18)",
          {},
          joined({scenarioOptions(),
                  axisOptions("a0, Omega, alpha, beta, gamma (uniform chains), mu, eta (friction "
                              "on), n (uniform chains), X0 (all X_i0), X0.<i>, V0 (all initial "
                              "velocities V_i0), V0.<i>"),
                  sweepOptions()}),
          "  under mpirun -np N the cells are shared among the N ranks; rank 0 writes\n"},
         sweepCommand});
    t.push_back(
        {{"map",
          "run a scenario over a grid of two parameters (Fig. 13)",
          {},
          joined({scenarioOptions(),
                  {
                      {"x", "NAME:FROM:TO:STEP",
                       "the x axis (also NAME=V1,V2,...); the parameters of `chainlab-cli sweep`"},
                      {"y", "NAME:FROM:TO:STEP", "the y axis, the same way"},
                  },
                  sweepOptions()}),
          "  outputs as for sweep (--shard and mpirun too); the PNG maps the first oscillator,\n"
          "  with the Eq. 35 curve when one axis is Omega\n"},
         mapCommand});
    t.push_back(
        {{"section",
          "stroboscopic (Poincare) section at tau_s + kT and the response class",
          {},
          joined({scenarioOptions(),
                  sectionOptions("200", "64"),
                  {
                      lyapunovPeriods("after the section"),
                      {"csv", "FILE", "columns k,tau,X1..Xn,V1..Vn"},
                      {"json", "FILE", "settings, classification, points, end state, solver stats"},
                      {"png", "FILE",
                       "X_i against X_i' = dX_i/dtau, one colour per oscillator, titled with "
                       "Omega and the response class (offscreen)"},
                      pngSize(),
                      {"oscillators", "LIST", "the oscillators drawn, e.g. 1,last", "all"},
                      quiet(),
                  }}),
          ""},
         sectionCommand});
    t.push_back(
        {{"bifurcation",
          "section points over a parameter swept up and/or down (hysteresis)",
          {},
          joined(
              {scenarioOptions(),
               axisOptions("a0, Omega, alpha, beta, gamma (uniform chains), mu, eta"),
               {
                   {"direction", "up|down|both",
                    "up/down: each value starts from the end state of the one before; both: "
                    "the two in parallel",
                    "both"},
                   {"oscillators", "LIST", "oscillators reported and drawn, e.g. 1,3", "last"},
               },
               sectionOptions("200", "64"),
               {
                   lyapunovPeriods("after the section"),
                   {"csv", "FILE", "columns parameter,direction,oscillator,X,V (one row a point)"},
                   {"json", "FILE", "definition, and per cell its status, class and points"},
                   {"png", "FILE",
                    "the diagram as the GUI draws it: X_i against the parameter, up and down "
                    "in two colours"},
                   pngSize(),
                   threads("parallel values"),
                   quiet(),
               }}),
          ""},
         bifurcationCommand});
    t.push_back(
        {{"reproduce",
          "run one of the paper's experiments and write its CSV and PNG",
          {{"FIG",
            "fig5, fig9, fig10, fig11, fig13, fig14, fig16, fig18 (sweeps and maps at the "
            "paper's ranges), or a single-run preset (fig2, fig6a, fig6b, fig7a, ...)"}},
          {
              {"out", "DIR", "the folder written", "."},
              {"coarse", "", "fewer values per sweep, for a quick look"},
              threads("parallel cells"),
              {"no-png", "", "no figures"},
              quiet(),
          },
          "  under mpirun -np N the cells of its sweeps and maps are shared among the ranks\n"},
         reproduceCommand});
    t.push_back(
        {{"lyapunov",
          "Lyapunov exponents of the equations of motion (Benettin's method, JSON)",
          {},
          joined({scenarioOptions(),
                  {
                      {"exponents", "M", "the M largest exponents, 1..2n (2n: all)", "1"},
                      {"transient-periods", "K", "forcing periods integrated first", "100"},
                      {"periods", "P", "periods averaged, one renormalisation each", "500"},
                      {"json", "FILE", "the document", "stdout"},
                  }}),
          "  JSON: lyapunov_exponents (largest first, 1/tau), convergence (running estimate\n"
          "  after each period), convergence_band, sum, trace_jacobian, verdict (chaotic when\n"
          "  the largest exceeds 1e-3 by more than its band); with friction the implicit\n"
          "  rosenbrock4 integrates (stiff tangent dynamics)\n"},
         lyapunovCommand});
    t.push_back(
        {{"spectrum",
          "amplitude spectrum of X1..Xn over whole periods of the steady state (CSV, PNG)",
          {},
          joined(
              {scenarioOptions(),
               {
                   {"periods", "P", "whole forcing periods transformed; bins omega = k Omega / P",
                    "analysis.window_periods"},
                   {"transient-periods", "K", "periods discarded first",
                    "the run's tau_end less P"},
                   {"csv", "FILE",
                    "columns omega,X1..Xn: one-sided amplitudes in units of X (stdout when "
                    "none of --csv, --json, --png is given)"},
                   {"json", "FILE",
                    "per oscillator the amplitudes at k Omega (k = 0..H) and the peaks with "
                    "their harmonic numbers omega/Omega"},
                   {"harmonics", "H", "the harmonics listed and drawn", "10"},
                   {"peak-floor", "R", "peaks listed down to R times the largest", "1e-4"},
                   {"png", "FILE",
                    "log amplitude against omega up to (H + 1/2) Omega, the harmonics k Omega "
                    "dotted"},
                   pngSize(),
                   {"oscillators", "LIST", "the oscillators drawn", "all"},
               }}),
          ""},
         spectrumCommand});
    t.push_back({{"merge",
                  "join the shards' --json files of a sweep, map or basin map into the whole",
                  {{"PART.json", "the shards' --json files", true}},
                  {
                      {"csv", "FILE", "as the whole run's --csv"},
                      {"json", "FILE", "as the whole run's --json"},
                      {"png", "FILE", "as the whole run's --png"},
                      {"plot", "QUANTITY", "the quantity plotted, as for sweep", "dtau_max"},
                  },
                  "  writes what one run of the whole sweep, map or basin map writes; every cell "
                  "must\n  be in exactly one part\n"},
                 mergeCommand});
    t.push_back(
        {{"floquet",
          "a periodic orbit by shooting, its Floquet multipliers and stability",
          {},
          joined({scenarioOptions(),
                  shootingOptions(),
                  {
                      {"slow-flow", "a1,..,an,phi1,..,phin",
                       "the guess from slow-flow amplitudes and phases: X_i = a_i cos phi_i, V_i "
                       "= -Omega a_i sin phi_i"},
                      {"max-iterations", "I", "Newton iterations at most", "40"},
                      {"json", "FILE", "the document"},
                      quiet(),
                  }}),
          "  guess: by default the scenario's run to tau_end, carried on to tau = 0 mod T\n"
          "  JSON: converged, state {X, V} at tau = 0 mod K T, multipliers [[re, im], ...]\n"
          "  by decreasing modulus, moduli, stable (every |mu| < 1), iterations, residual,\n"
          "  tolerance, solver; exit code 3 when Newton does not converge\n"},
         floquetCommand});
    t.push_back(
        {{"basins",
          "basins of attraction over two initial-state coordinates (CSV, JSON, PNG)",
          {},
          joined(
              {scenarioOptions(),
               {
                   {"x", "NAME:FROM:TO:STEP",
                    "initial-state coordinate X0.<i>, V0.<i>, X0 or V0 (all oscillators), also "
                    "as NAME=V1,V2,..., e.g. X0.1:-3:3:0.2"},
                   {"y", "NAME:FROM:TO:STEP", "the second coordinate, e.g. V0.1:-3:3:0.2"},
               },
               attractorOptions(),
               {
                   {"scout-stride", "S",
                    "every S-th cell along each axis is a scout, run as above; the stable "
                    "period-1 orbits the scouts reach are shot (S < 2: off)",
                    "4"},
                   {"recurrence-radius", "R",
                    "any other cell is settled on such an orbit once, for M periods in a row, "
                    "its point is within R of the orbit's amplitude scale and steps as the "
                    "orbit's linearisation (monodromy) predicts (0: off)",
                    "0.5"},
                   {"recurrence-periods", "M", "the periods in a row of --recurrence-radius", "5"},
                   {"linearity-tolerance", "L",
                    "the prediction of --recurrence-radius holds to within L of the distance",
                    "0.05"},
                   {"no-orbits", "",
                    "do not shoot the periodic orbit through each attractor (by default its "
                    "Floquet multipliers confirm it and its amplitudes are the exact orbit's)"},
                   {"csv", "FILE",
                    "one row per cell: x, y, attractor id, label, period, settled_at, boundary "
                    "(-1 not settled, -2 diverged, -3 cancelled)"},
                   {"json", "FILE",
                    "attractors (label, kind, period, amplitude per oscillator, cells, "
                    "fraction, section points, orbit: the shot orbit's state, multipliers, "
                    "stable) and the cells' ids"},
                   {"png", "FILE",
                    "the basins in categorical colours with a legend, the basin boundary "
                    "outlined"},
                   pngSize(),
                   threads("parallel cells"),
                   quiet(),
                   {"shard", "K/N",
                    "only shard K of N, its cells' verdicts to --json; `chainlab-cli merge` "
                    "joins the shards into the map (under mpirun: no shard, the cells are "
                    "shared among the ranks)"},
               }}),
          ""},
         basinsCommand});
    t.push_back(
        {{"multistability",
          "number of coexisting attractors over two parameters (CSV, JSON, PNG)",
          {},
          joined({scenarioOptions(),
                  {
                      {"x", "NAME:FROM:TO:STEP",
                       "parameter a0, Omega, alpha, beta, gamma, mu or eta, also as "
                       "NAME=V1,V2,..., e.g. Omega:1.9:2.3:0.02"},
                      {"y", "NAME:FROM:TO:STEP", "the second parameter, e.g. a0:0.1:1:0.05"},
                      {"starts", "K", "initial states per cell, the same in every cell", "8"},
                      {"seed", "S", "the states' seed (SplitMix64, reproducible)", "1"},
                      {"box-x", "BX", "X_i0 uniform in [-BX, BX]", "2"},
                      {"box-v", "BV", "V_i0 uniform in [-BV, BV]", "2"},
                  },
                  attractorOptions(),
                  {
                      {"csv", "FILE",
                       "one row per cell: x, y, attractors, not_settled, diverged, cancelled, "
                       "periods, status"},
                      {"json", "FILE", "definition, starts, and per cell the attractors found"},
                      {"png", "FILE", "the map coloured by the number of attractors"},
                      pngSize(),
                      threads("parallel cells"),
                      quiet(),
                  }}),
          ""},
         multistabilityCommand});
    t.push_back(
        {{"steady",
          "steady states of the slow flow (Eqs. 18-19) and their stability",
          {},
          joined({scenarioOptions(),
                  {
                      {"json", "FILE",
                       "states [{a, phi, stable, stability (stable, saddle: a real unstable "
                       "eigenvalue, unstable: complex pairs only), unstable_count, eigenvalues "
                       "[[re, im]], residual, start}]"},
                      {"random-starts", "N", "seeded random Newton starts", "24"},
                      {"seed", "S", "their seed"},
                      quiet(),
                  }}),
          "  fixed points of the averaged equations in Cartesian amplitudes by Newton from the\n"
          "  linear response, the initial state, rest and N seeded random starts, each\n"
          "  repeated with the solutions found deflated; no friction term (friction off)\n"
          "  table on stdout: stability, max Re lambda, a_i, phi_i (X_i ~ a_i cos(Omega tau +\n"
          "  phi_i))\n"},
         steadyCommand});
    t.push_back(
        {{"continue",
          "steady states or periodic orbits continued in a parameter, with folds",
          {},
          joined({scenarioOptions(),
                  {
                      {"param", "NAME",
                       "a0, Omega, alpha, beta, gamma (uniform chains), or a link: "
                       "alpha_left.<i>, alpha_right.<i>, beta_left.<i>, ..., gamma_right.<i> "
                       "(slow flow only); mu, eta (orbits only: the slow flow has no friction)"},
                      {"from", "A", "the start of the parameter range"},
                      {"to", "B", "its end"},
                      {"method", "slowflow|orbit",
                       "slowflow: steady states of Eqs. 18-19 by pseudo-arclength continuation "
                       "from every state at A, and from the states at B no branch reached; "
                       "orbit: periodic orbits of the full equations by shooting, one branch "
                       "from the orbit at A shot from --state or from the scenario's run at A",
                       "slowflow"},
                      {"one-end", "", "slowflow: continue from the states at A only"},
                      {"csv", "FILE",
                       "one row a point: branch, parameter, a1..an, stable, stability, "
                       "newton_iterations, event (orbit: parameter, A1..An, stable, "
                       "max_modulus, newton_iterations, event)"},
                      {"json", "FILE",
                       "branches with their points and events, and events [{type (fold, hopf, "
                       "branch_point, period_doubling, neimark_sacker), parameter, index, ...}]"},
                      {"png", "FILE", "a_i against the parameter, stable solid, unstable dashed"},
                      pngSize(),
                      {"oscillators", "LIST", "the oscillators drawn", "all"},
                      {"max-step", "H", "largest arclength step on small branches", "0.05"},
                      {"max-points", "N", "points per branch", "5000"},
                      {"max-branches", "N", "branches at most", "8"},
                      {"random-starts", "N", "slowflow: random starts of the steady states at A",
                       "24"},
                      {"seed", "S", "their seed"},
                      quiet(),
                  },
                  shootingOptions()}),
          "  --method orbit: --periods, --segments, --tolerance, --rtol, --atol, --threads as\n"
          "  for floquet; events fold, period_doubling, neimark_sacker from the Floquet\n"
          "  multipliers\n"},
         continueCommand});
    t.push_back(
        {{"spacetime",
          "X_i(tau) of a long chain over a tau window as a heat map (PNG, CSV, HDF5)",
          {},
          joined({scenarioOptions(),
                  {
                      {"from", "TAU", "the window's start",
                       "the last analysis.window_periods periods up to run.tau_end"},
                      {"to", "TAU", "the window's end; the run ends there", "run.tau_end"},
                      {"png", "FILE", "i against tau coloured by X_i, with a colour bar"},
                      pngSize(),
                      {"columns", "C",
                       "the decimated grid's tau columns; each cell keeps the sample of largest "
                       "|X_i| in it",
                       "the --png width, else 800"},
                      {"rows", "R", "the decimated grid's oscillator bins",
                       "the --png height, else 600"},
                      {"csv", "FILE",
                       "the decimated grid: tau_from,tau_to, then one column per oscillator "
                       "bin (X<first>-<last>)"},
                      {"h5", "FILE",
                       "the full window, every sample and oscillator: datasets tau, X0, X, V "
                       "(chunked, compressed), scenario attribute"},
                      quiet(),
                  }}),
          ""},
         spaceTimeCommand});
    t.push_back({{"presets",
                  "list the presets (one per figure of the paper, and teaching demos)",
                  {},
                  {{"paths", "", "the file of each preset too"}},
                  ""},
                 presetsCommand});
    t.push_back({{"completion",
                  "a shell completion script (bash) for the commands and their options",
                  {{"SHELL", "bash"}},
                  {},
                  "  e.g. source <(chainlab-cli completion bash); installed as\n"
                  "  share/bash-completion/completions/chainlab-cli\n"},
                 completionCommand});
    return t;
}

}  // namespace

const std::vector<Command>& commands() {
    static const std::vector<Command> all = table();
    return all;
}

const Command* findCommand(const std::string& name) {
    for (const Command& c : commands()) {
        if (c.spec.name == name) return &c;
    }
    return nullptr;
}

}  // namespace chainlab::cli
