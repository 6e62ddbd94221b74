// chainlab-cli: the headless front end of the ChainLab core, for batch work and scripts.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "cli_common.hpp"
#include "commands.hpp"
#include "distributed_jobs.hpp"
#include "mpi_jobs.hpp"
#include "provenance.hpp"

#ifndef CHAINLAB_VERSION
#define CHAINLAB_VERSION "0.0.0"
#endif

namespace chainlab::cli {

namespace {

constexpr const char* kScenarioUsage =
    "  --preset NAME          start from a preset (see `chainlab-cli presets`)\n"
    "  --scenario FILE        start from a scenario JSON file (schema 1), a GUI session\n"
    "                         (.chainlab) or a JSON result of chainlab-cli (its provenance)\n"
    "  --set KEY.PATH=VALUE   override any scenario field, e.g. --set excitation.Omega=0.4\n"
    "                         (repeatable; without --preset/--scenario: the basic data set)\n";

}  // namespace

// Only the commands that read a scenario list the scenario options.
std::string commandUsage(const Command& c) {
    const bool takesScenario = std::strstr(c.usage, "[SCENARIO]") != nullptr;
    return std::string(c.usage) + (takesScenario ? kScenarioUsage : "");
}

const std::vector<Command>& commands() {
    static const std::vector<Command> table{
        {"simulate", "integrate the full equations of motion (Eq. 7) and analyse the steady state",
         "usage: chainlab-cli simulate [SCENARIO] [--csv FILE] [--json FILE] [--h5 FILE]\n"
         "                             [--png FILE [--png-size WxH]] [--quiet]\n"
         "  --csv FILE             trace, columns tau,X0,X1..Xn,V1..Vn (streamed)\n"
         "  --h5 FILE              the same trace as HDF5: datasets tau, X0, X, V (chunked,\n"
         "                         compressed), attributes scenario, chainlab_version\n"
         "  --json FILE            summary: per oscillator amplitude, harmonic_amplitude,\n"
         "                         dtau_max, r_max (vs X0 and neighbour), regime; solver stats;\n"
         "                         transmission: penetration_depth (e-folding length in\n"
         "                         oscillators of the amplitude along the chain)\n"
         "  --png FILE             transmission: amplitude of X_i against i (log), the fit\n"
         "  --quiet                no summary table on stdout\n",
         simulateCommand},
        {"slowflow", "integrate the averaged slow-flow equations (Eqs. 18-19)",
         "usage: chainlab-cli slowflow [SCENARIO] [--csv FILE] [--error-csv FILE] [--quiet]\n"
         "  --csv FILE             columns tau,a1..an,phi1..phin\n"
         "  --error-csv FILE       averaging error e_i = X_i - a_i cos(Omega tau + phi_i) (Eq. "
         "21)\n",
         slowFlowCommand},
        {"modes", "natural frequencies, mode shapes and synchronisation predictions (JSON)",
         "usage: chainlab-cli modes [SCENARIO] [--json FILE] [--shapes]   (stdout without --json)\n"
         "  --shapes               mode shapes also for n > 2000 (n x n numbers)\n",
         modesCommand},
        {"response", "linear damped steady-state amplitudes versus Omega (CSV, Fig. 5)",
         "usage: chainlab-cli response [SCENARIO] [--from W] [--to W] [--points N] [--csv FILE]\n"
         "  defaults: --from 0.01 --to 3 --points 600; stdout without --csv\n",
         responseCommand},
        {"sweep", "run a scenario over a range of one parameter (Figs. 9-11, 14, 16, 18)",
         "usage: chainlab-cli sweep [SCENARIO] --param NAME (--from A --to B --step H | --values\n"
         "                          V1,V2,...) [--omega-from prediction|fixed]\n"
         "                          [--oscillators 1,2,3|last] [--csv FILE] [--json FILE]\n"
         "                          [--png FILE [--plot QUANTITY]] [--threads N]\n"
         "                          [--lyapunov-periods N]\n"
         "  --param NAME           a0, Omega, alpha, beta, gamma (uniform chains), mu, eta\n"
         "                         (friction on), n (uniform chains), X0 (all X_i0), X0.<i>,\n"
         "                         V0 (all initial velocities V_i0), V0.<i>\n"
         "  --omega-from prediction  Omega of each cell from Eq. 35 (Eq. 29 mean if not uniform)\n"
         "  --oscillators LIST     oscillators reported (default last; last = n of each cell)\n"
         "  --csv FILE             one row per cell: parameter, dtau_max_<i>, r_max_<i>,\n"
         "                         amplitude_<i>, range_<i>, regime_<i> per oscillator,\n"
         "                         response, period (the cell's class), status\n"
         "  --json FILE            definition + results (reloadable by the GUI)\n"
         "  --png FILE             plot (offscreen); --plot dtau_max (default), r_max,\n"
         "                         amplitude, range, dtau_max_neighbour, r_max_neighbour,\n"
         "                         period (a map coloured by response period)\n"
         "  --threads N            parallel cells (default: all cores); progress on stderr\n"
         "  --lyapunov-periods N   cells that are not periodic: chaotic, quasi-periodic or not\n"
         "                         settled by the largest Lyapunov exponent over N periods\n"
         "                         continuing the cell's run (default 0: off)\n"
         "  --shard K/N            run only shard K of N (cells K-1, K-1+N, ...; needs --json;\n"
         "                         join the shards' files with `chainlab-cli merge`)\n"
         "  --load FILE            re-plot a saved --json result (with --csv/--png), no run\n"
         "  --h5 FILE              the cells as HDF5 datasets (axis values, Omega, status,\n"
         "                         period; cells x oscillators: dtau_max, r_max, amplitude, ...)\n"
         "  under mpirun -np N the cells are shared among the N ranks; rank 0 writes\n",
         sweepCommand},
        {"map", "run a scenario over a grid of two parameters (Fig. 13)",
         "usage: chainlab-cli map [SCENARIO] --x NAME:FROM:TO:STEP --y NAME:FROM:TO:STEP\n"
         "                        [--omega-from ...] [--oscillators ...] [--csv FILE]\n"
         "                        [--json FILE] [--png FILE [--plot QUANTITY]] [--threads N]\n"
         "                        [--lyapunov-periods N] [--shard K/N]\n"
         "  axes also as NAME=V1,V2,...; names and outputs as for sweep (--shard and mpirun\n"
         "  too); the PNG maps the first oscillator, with the Eq. 35 curve when one axis is "
         "Omega\n",
         mapCommand},
        {"section", "stroboscopic (Poincare) section at tau_s + kT and the response class",
         "usage: chainlab-cli section [SCENARIO] [--transient-periods P] [--periods K]\n"
         "                            [--phase F] [--tolerance E] [--csv FILE] [--json FILE]\n"
         "                            [--png FILE [--png-size WxH] [--oscillators LIST]]\n"
         "                            [--lyapunov-periods N] [--quiet]\n"
         "  --transient-periods P  periods integrated before the first point (default 200)\n"
         "  --periods K            points, one per period T = 2 pi/Omega (default 64)\n"
         "  --phase F              tau_s = F T, F in [0, 1) (default 0)\n"
         "  --tolerance E          period-p when every point returns within E of the orbit's\n"
         "                         amplitude scale after p periods, p <= 16 (default 1e-4)\n"
         "  --lyapunov-periods N   a response that is not periodic: chaotic, quasi-periodic or\n"
         "                         not settled by its largest Lyapunov exponent over N periods\n"
         "                         after the section (default 0: off)\n"
         "  --csv FILE             columns k,tau,X1..Xn,V1..Vn\n"
         "  --json FILE            settings, classification, points, end state, solver stats\n"
         "  --png FILE             X_i against X_i' = dX_i/dtau, one colour per oscillator,\n"
         "                         titled with Omega and the response class (offscreen)\n"
         "  --png-size WxH         the PNG's size in pixels (default 900x600)\n"
         "  --oscillators LIST     the oscillators drawn, e.g. 1,last (default all)\n",
         sectionCommand},
        {"bifurcation", "section points over a parameter swept up and/or down (hysteresis)",
         "usage: chainlab-cli bifurcation [SCENARIO] --param NAME (--from A --to B --step H |\n"
         "                                --values V1,V2,...) [--direction up|down|both]\n"
         "                                [--oscillators 1,3|last] [--transient-periods P]\n"
         "                                [--periods K] [--phase F] [--tolerance E]\n"
         "                                [--csv FILE] [--json FILE] [--threads N] [--quiet]\n"
         "                                [--png FILE [--png-size WxH]]\n"
         "  --param NAME           a0, Omega, alpha, beta, gamma (uniform chains), mu, eta\n"
         "  --direction            up/down: each value starts from the end state of the one\n"
         "                         before; both (default): the two in parallel\n"
         "  --oscillators LIST     oscillators reported and drawn (default last)\n"
         "  --csv FILE             columns parameter,direction,oscillator,X,V (one row a point)\n"
         "  --json FILE            definition, and per cell its status, class and points\n"
         "  --png FILE             the diagram as the GUI draws it: X_i against the parameter,\n"
         "                         up and down in two colours (--png-size WxH, default 900x600)\n"
         "  section options as for `section` (defaults: 200 transient periods, 64 points)\n",
         bifurcationCommand},
        {"reproduce", "run one of the paper's experiments and write its CSV and PNG",
         "usage: chainlab-cli reproduce FIG --out DIR [--coarse] [--threads N] [--no-png]\n"
         "  FIG: fig5, fig9, fig10, fig11, fig13, fig14, fig16, fig18 (sweeps and maps at the\n"
         "       paper's ranges), or a single-run preset (fig2, fig6a, fig6b, fig7a, ...)\n"
         "  --coarse               fewer values per sweep, for a quick look\n"
         "  under mpirun -np N the cells of its sweeps and maps are shared among the ranks\n",
         reproduceCommand},
        {"lyapunov", "Lyapunov exponents of the equations of motion (Benettin's method, JSON)",
         "usage: chainlab-cli lyapunov [SCENARIO] [--exponents M] [--transient-periods K]\n"
         "                             [--periods P] [--json FILE]   (stdout without --json)\n"
         "  --exponents M          the M largest exponents, 1..2n (default 1; 2n: all)\n"
         "  --transient-periods K  forcing periods integrated first (default 100)\n"
         "  --periods P            periods averaged, one renormalisation each (default 500)\n"
         "  JSON: lyapunov_exponents (largest first, 1/tau), convergence (running estimate\n"
         "  after each period), convergence_band, sum, trace_jacobian, verdict (chaotic when\n"
         "  the largest exceeds 1e-3 by more than its band); with friction the implicit\n"
         "  rosenbrock4 integrates (stiff tangent dynamics)\n",
         lyapunovCommand},
        {"spectrum",
         "amplitude spectrum of X1..Xn over whole periods of the steady state (CSV, PNG)",
         "usage: chainlab-cli spectrum [SCENARIO] [--periods P] [--transient-periods K]\n"
         "                             [--csv FILE] [--json FILE] [--harmonics H]\n"
         "                             [--peak-floor R] [--png FILE [--png-size WxH]\n"
         "                             [--oscillators LIST]]\n"
         "  --periods P            whole forcing periods transformed (default\n"
         "                         analysis.window_periods); bins omega = k Omega / P\n"
         "  --transient-periods K  periods discarded first (default: the run's tau_end less P)\n"
         "  --csv FILE             columns omega,X1..Xn: one-sided amplitudes in units of X\n"
         "                         (stdout when none of --csv, --json, --png is given)\n"
         "  --json FILE            per oscillator the amplitudes at k Omega (k = 0..H, default\n"
         "                         10) and the peaks with their harmonic numbers omega/Omega\n"
         "  --peak-floor R         peaks listed down to R times the largest (default 1e-4)\n"
         "  --png FILE             log amplitude against omega up to (H + 1/2) Omega, the\n"
         "                         harmonics k Omega dotted; --oscillators LIST drawn (default\n"
         "                         all), --png-size WxH (default 900x600)\n",
         spectrumCommand},
        {"merge", "join the shards' --json files of a sweep, map or basin map into the whole",
         "usage: chainlab-cli merge PART.json [PART.json ...] [--csv FILE] [--json FILE]\n"
         "                          [--png FILE [--plot QUANTITY]]\n"
         "  writes what one run of the whole sweep, map or basin map writes; every cell must\n"
         "  be in exactly one part\n",
         mergeCommand},
        {"floquet", "a periodic orbit by shooting, its Floquet multipliers and stability",
         "usage: chainlab-cli floquet [SCENARIO] [--state X1,..,Xn,V1,..,Vn | --slow-flow\n"
         "                            a1,..,an,phi1,..,phin] [--periods K] [--segments M]\n"
         "                            [--tolerance E] [--max-iterations I] [--rtol R]\n"
         "                            [--atol A] [--threads N] [--json FILE] [--quiet]\n"
         "  guess: by default the scenario's run to tau_end, carried on to tau = 0 mod T;\n"
         "         --state the state at tau = 0 mod T; --slow-flow X_i = a_i cos phi_i,\n"
         "         V_i = -Omega a_i sin phi_i\n"
         "  --periods K            the orbit's period K T (default 1; 2 for a 1/2 subharmonic)\n"
         "  --segments M           multiple shooting with M segments (default 1: single)\n"
         "  --tolerance E          Newton stops at matching error <= E max(1, |x|) (1e-10)\n"
         "  --rtol R --atol A      the period map's integration (default 1e-11, 1e-12)\n"
         "  JSON: converged, state {X, V} at tau = 0 mod K T, multipliers [[re, im], ...]\n"
         "  by decreasing modulus, moduli, stable (every |mu| < 1), iterations, residual,\n"
         "  tolerance, solver; exit code 3 when Newton does not converge\n",
         floquetCommand},
        {"basins", "basins of attraction over two initial-state coordinates (CSV, JSON, PNG)",
         "usage: chainlab-cli basins [SCENARIO] --x X0.1:-3:3:0.2 --y V0.1:-3:3:0.2\n"
         "                           [--periods N] [--check-every C] [--points K]\n"
         "                           [--max-cycle P] [--settle-tolerance E]\n"
         "                           [--match-tolerance M] [--divergence-bound B]\n"
         "                           [--extrapolation-tolerance X] [--no-orbits]\n"
         "                           [--recurrence-radius R] [--recurrence-periods M]\n"
         "                           [--linearity-tolerance L] [--scout-stride S]\n"
         "                           [--csv FILE] [--json FILE] [--png FILE [--png-size WxH]]\n"
         "                           [--threads N] [--quiet] [--shard K/N]\n"
         "  --x, --y               initial-state coordinates X0.<i>, V0.<i>, X0 or V0 (all\n"
         "                         oscillators), as NAME:FROM:TO:STEP or NAME=V1,V2,...\n"
         "  --periods N            forcing periods a cell may run (default 300)\n"
         "  --check-every C        the section points are classified every C periods (10)\n"
         "  --points K             the last K points are classified (32)\n"
         "  --max-cycle P          period-p attractors up to p = P (8)\n"
         "  --settle-tolerance E   settled when the points return within E of their amplitude\n"
         "                         scale after p periods (1e-4); the cell stops there\n"
         "  --match-tolerance M    two cells reach one attractor when their cycles agree within\n"
         "                         M of the amplitude scale, over every shift of the cycle (1e-2)\n"
         "  --divergence-bound B   diverged when |X_i| or |V_i|/Omega exceeds B (1e4)\n"
         "  --extrapolation-tolerance X  settled on a fixed point extrapolated from the last\n"
         "                         points once it moves by < X of the scale over 3 checks and\n"
         "                         the points close in on it (1e-3; 0: the points alone)\n"
         "  --scout-stride S       every S-th cell along each axis is a scout, run as above\n"
         "                         (4); the stable period-1 orbits the scouts reach are shot\n"
         "  --recurrence-radius R  and any other cell is settled on such an orbit once, for M\n"
         "  --recurrence-periods M periods in a row (5), its point is within R (0.5) of the\n"
         "  --linearity-tolerance L  orbit's amplitude scale and steps as the orbit's\n"
         "                         linearisation (monodromy) predicts to within L (0.05) of\n"
         "                         its distance; R 0 or S < 2: off\n"
         "  --no-orbits            do not shoot the periodic orbit through each attractor\n"
         "                         (by default its Floquet multipliers confirm it and its\n"
         "                         amplitudes are the exact orbit's)\n"
         "  --csv FILE             one row per cell: x, y, attractor id, label, period,\n"
         "                         settled_at, boundary (-1 not settled, -2 diverged,\n"
         "                         -3 cancelled)\n"
         "  --json FILE            attractors (label, kind, period, amplitude per oscillator,\n"
         "                         cells, fraction, section points, orbit: the shot orbit's\n"
         "                         state, multipliers, stable) and the cells' ids\n"
         "  --png FILE             the basins in categorical colours with a legend, the basin\n"
         "                         boundary outlined\n"
         "  --shard K/N            only shard K of N, its cells' verdicts to --json; `merge`\n"
         "                         joins the shards into the map (under mpirun: no shard, the\n"
         "                         cells are shared among the ranks)\n",
         basinsCommand},
        {"multistability", "number of coexisting attractors over two parameters (CSV, JSON, PNG)",
         "usage: chainlab-cli multistability [SCENARIO] --x Omega:1.9:2.3:0.02 --y a0:0.1:1:0.05\n"
         "                                   [--starts K] [--seed S] [--box-x BX] [--box-v BV]\n"
         "                                   [attractor options as for basins] [--csv FILE]\n"
         "                                   [--json FILE] [--png FILE [--png-size WxH]]\n"
         "                                   [--threads N] [--quiet]\n"
         "  --x, --y               parameters a0, Omega, alpha, beta, gamma, mu, eta\n"
         "  --starts K             initial states per cell (default 8), the same in every cell:\n"
         "                         X_i0 uniform in [-BX, BX], V_i0 in [-BV, BV] (default 2, 2)\n"
         "  --seed S               the states' seed (default 1; SplitMix64, reproducible)\n"
         "  --csv FILE             one row per cell: x, y, attractors, not_settled, diverged,\n"
         "                         cancelled, periods, status\n"
         "  --json FILE            definition, starts, and per cell the attractors found\n"
         "  --png FILE             the map coloured by the number of attractors\n",
         multistabilityCommand},
        {"steady", "steady states of the slow flow (Eqs. 18-19) and their stability",
         "usage: chainlab-cli steady [SCENARIO] [--json FILE] [--random-starts N] [--seed S]\n"
         "                           [--quiet]\n"
         "  fixed points of the averaged equations in Cartesian amplitudes by Newton from the\n"
         "  linear response, the initial state, rest and N seeded random starts (default 24),\n"
         "  each repeated with the solutions found deflated; no friction term (friction off)\n"
         "  --json FILE            states [{a, phi, stable, stability (stable, saddle: a real\n"
         "                         unstable eigenvalue, unstable: complex pairs only),\n"
         "                         unstable_count, eigenvalues [[re, im]], residual, start}]\n"
         "  table on stdout: stability, max Re lambda, a_i, phi_i (X_i ~ a_i cos(Omega tau +\n"
         "  phi_i))\n",
         steadyCommand},
        {"continue", "steady states or periodic orbits continued in a parameter, with folds",
         "usage: chainlab-cli continue [SCENARIO] --param NAME --from A --to B\n"
         "                             [--method slowflow|orbit] [--csv FILE] [--json FILE]\n"
         "                             [--png FILE [--png-size WxH] [--oscillators LIST]]\n"
         "                             [--max-step H] [--max-points N] [--max-branches N]\n"
         "                             [--one-end] [--random-starts N] [--seed S] [--quiet]\n"
         "                             [--periods K] [--segments M] [--tolerance E] [--rtol R]\n"
         "                             [--atol A] [--threads N] [--state X1,..,Xn,V1,..,Vn]\n"
         "  --param NAME           a0, Omega, alpha, beta, gamma (uniform chains), or a link:\n"
         "                         alpha_left.<i>, alpha_right.<i>, beta_left.<i>, ...,\n"
         "                         gamma_right.<i> (slow flow only); mu, eta (orbits only: the\n"
         "                         slow flow has no friction)\n"
         "  --method slowflow      (default) steady states of Eqs. 18-19 by pseudo-arclength\n"
         "                         continuation from every state at A, and from the states at B\n"
         "                         no branch reached (--one-end: from A only)\n"
         "  --method orbit         periodic orbits of the full equations by shooting (period\n"
         "                         --periods K times T, --segments M, --tolerance, --rtol,\n"
         "                         --atol, --threads as for floquet), one branch from the orbit\n"
         "                         at A shot from --state or from the scenario's run at A;\n"
         "                         events fold, period_doubling, neimark_sacker from the\n"
         "                         Floquet multipliers; CSV parameter, A1..An, stable,\n"
         "                         max_modulus, newton_iterations, event\n"
         "  --csv FILE             one row a point: branch, parameter, a1..an, stable,\n"
         "                         stability, newton_iterations, event\n"
         "  --json FILE            branches with their points and events, and events [{type\n"
         "                         (fold, hopf, branch_point, period_doubling, neimark_sacker),\n"
         "                         parameter, index, ...}]\n"
         "  --png FILE             a_i against the parameter, stable solid, unstable dashed\n"
         "  --max-step H           largest arclength step on small branches (default 0.05)\n"
         "  --max-points N         points per branch (default 5000); --max-branches (8)\n",
         continueCommand},
        {"spacetime", "X_i(tau) of a long chain over a tau window as a heat map (PNG, CSV, HDF5)",
         "usage: chainlab-cli spacetime [SCENARIO] [--from TAU] [--to TAU] [--png FILE\n"
         "                              [--png-size WxH]] [--csv FILE] [--h5 FILE]\n"
         "                              [--columns C] [--rows R] [--quiet]\n"
         "  --from, --to TAU       the window (default: the last analysis.window_periods\n"
         "                         periods up to run.tau_end); the run ends at --to\n"
         "  --png FILE             i against tau coloured by X_i, with a colour bar\n"
         "  --columns C, --rows R  the decimated grid: C tau columns, R oscillator bins\n"
         "                         (default the --png size, else 800 x 600); each cell keeps\n"
         "                         the sample of largest |X_i| in it\n"
         "  --csv FILE             the decimated grid: tau_from,tau_to, then one column per\n"
         "                         oscillator bin (X<first>-<last>)\n"
         "  --h5 FILE              the full window, every sample and oscillator: datasets\n"
         "                         tau, X0, X, V (chunked, compressed), scenario attribute\n",
         spaceTimeCommand},
        {"presets", "list the presets (one per figure of the paper, and teaching demos)",
         "usage: chainlab-cli presets [--paths]\n", presetsCommand},
        {"completion", "a shell completion script (bash) for the commands and their options",
         "usage: chainlab-cli completion bash\n"
         "  e.g. source <(chainlab-cli completion bash); installed as\n"
         "  share/bash-completion/completions/chainlab-cli\n",
         completionCommand},
    };
    return table;
}

bool helpRequested(const char* commandName, const Arguments& args) {
    for (const std::string& a : args) {
        if (a == "--help" || a == "-h") {
            for (const Command& c : commands()) {
                if (std::strcmp(c.name, commandName) == 0) {
                    std::printf("%s\n%s", c.summary, commandUsage(c).c_str());
                }
            }
            return true;
        }
    }
    return false;
}

void printHelp(std::FILE* out = stdout) {
    std::fprintf(out,
                 "chainlab-cli %s — periodically driven chain of coupled Duffing oscillators\n\n"
                 "usage: chainlab-cli COMMAND [OPTIONS]\n\ncommands:\n",
                 CHAINLAB_VERSION);
    for (const Command& c : commands()) std::fprintf(out, "  %-12s %s\n", c.name, c.summary);
    std::fprintf(
        out,
        "\n`chainlab-cli COMMAND --help` shows a command's options.\n"
        "files: - is standard output for --csv, --json, --png (one of them; the table is then\n"
        "       left out) and standard input for --scenario and --load; --png FILE writes PDF\n"
        "       or SVG when FILE ends in .pdf or .svg; every JSON written carries provenance:\n"
        "       chainlab_version, command_line and the whole scenario\n"
        "exit codes: 0 ok, 2 bad input (one line per problem, naming the field),\n"
        "            3 solver failure (data computed so far is written), 130 interrupted\n");
}

}  // namespace chainlab::cli

namespace {

int runCommand(int argc, char** argv) {
    using namespace chainlab::cli;
    if (argc < 2) {
        printHelp(stderr);  // a usage error: the help goes to stderr, stdout stays clean
        return kExitBadInput;
    }
    const std::string name = argv[1];
    if (name == "help" && argc > 2) {  // `chainlab-cli help COMMAND` = `COMMAND --help`
        for (const Command& c : commands()) {
            if (argv[2] == std::string(c.name)) return c.run({"--help"});
        }
    }
    if (name == "--help" || name == "-h" || name == "help") {
        printHelp();
        return kExitOk;
    }
    if (name == "--version" || name == "-V") {
        std::printf("chainlab-cli %s\n", CHAINLAB_VERSION);
        return kExitOk;
    }
    const Arguments args(argv + 2, argv + argc);
    for (const Command& c : commands()) {
        if (name == c.name) return c.run(args);
    }
    std::cerr << "chainlab-cli: unknown command \"" << name << "\" (see chainlab-cli --help)\n";
    return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace chainlab::cli;
    recordCommandLine(argc, argv);
    if (!startedByMpiLauncher()) return runCommand(argc, argv);
    // Under mpirun every rank starts here: rank 0 runs the command, the others serve its cells.
    std::string error;
    const MpiJobs* mpi = mpiJobs(&error);
    if (mpi == nullptr) {
        std::cerr << "chainlab-cli: started by an MPI launcher, but " << error << "\n";
        return kExitBadInput;
    }
    if (mpi->rank != 0) {
        {
            const InterruptGuard guard;
            mpi->serve(runJobCells);
        }
        mpi->finish(kExitOk);
        return kExitOk;
    }
    const int code = runCommand(argc, argv);
    mpi->finish(code);
    return code;
}
