// Docstrings of the Python module (module.cpp); the paper is cited as the C++ comments cite it.
namespace incontact::python::doc {

constexpr const char* module = R"(incontact: learn in-contact skills from demonstration and run them.

The Python face of the incontact C++ runtime (the same code the `incontact` executable runs):
an HSMM over pose, velocity and force (Racca et al., IROS 2016, eq. 1-5), Gaussian mixture
regression of the commanded twist and force (eq. 9-11), and a Cartesian impedance whose
stiffness follows each state's probability of contact (eq. 14-20).

    model = incontact.train(demos, states=10)      # list of arrays or dicts
    skill = incontact.Skill(model)
    skill.reset(pose); step = skill.step(pose)     # pose: x, y, z, qw, qx, qy, qz
    out = incontact.replay(model, poses)           # dict of arrays, as `incontact replay`
    incontact.export_header(model, "model.hpp")    # as `incontact export`

See docs/python.md.)";

constexpr const char* Model = R"(A skill model (docs/model-format.md): the HSMM, the contact model and the controller ranges.

Its fields are read-only numpy views of the model as loaded; `text` is the model file itself,
which `save()` writes unchanged. Made by `load_model()`, `Model.from_text()` or `train()`.)";
constexpr const char* Model_from_text = "Model.from_text(name, text): a model from a model file's text; `name` starts every error message.";
constexpr const char* Model_save = "save(path): writes the model file (the text as loaded or trained, byte for byte).";
constexpr const char* Model_name = "The file the model came from, or '<trained>'.";
constexpr const char* Model_text = "The model file's text (docs/model-format.md).";
constexpr const char* Model_states = "N, the number of HSMM states (1..MAX_STATES).";
constexpr const char* Model_force_dim = "F, the force axes: 3 (the paper's force) or 6 (a wrench).";
constexpr const char* Model_obs_dim = "D, the observation dimension: z = [x; xdot; q; qdot; f] has 14 + F values.";
constexpr const char* Model_t_max = "t_max, the longest duration in steps (Racca et al., IROS 2016, eq. 3).";
constexpr const char* Model_period = "tau, the control period in seconds (Racca et al., IROS 2016, eq. 12-13).";
constexpr const char* Model_initial = "pi, shape (N,): initial state probabilities (Racca et al., IROS 2016, eq. 1-5).";
constexpr const char* Model_transition =
    "A, shape (N, N): A[j, i] = a_ji, the probability of going from state j to state i; zero diagonal, "
    "a zero row marks a final state (Racca et al., IROS 2016, eq. 1-5).";
constexpr const char* Model_duration_mean =
    "muD, shape (N,): mean duration of each state, steps (Racca et al., IROS 2016, eq. 2).";
constexpr const char* Model_duration_variance =
    "sigmaD, shape (N,): variance of each state's duration, steps^2 (Racca et al., IROS 2016, eq. 2).";
constexpr const char* Model_mean =
    "mu, shape (N, D): mean[i] is state i's mean of z = [x; xdot; q; qdot; f] (Racca et al., IROS 2016, eq. 4-5).";
constexpr const char* Model_covariance =
    "Sigma, shape (N, D, D): covariance[i] is state i's covariance of z (Racca et al., IROS 2016, eq. 4-5).";
constexpr const char* Model_contact =
    "Shape (F, 4): per force axis phi, lambda (1/N), mu_F (N), sigma_F (N) of the contact mixture "
    "(Racca et al., IROS 2016, eq. 15-17).";
constexpr const char* Model_contact_probability =
    "eta, shape (F, N): eta[k, i], state i's probability of contact on force axis k (Racca et al., IROS 2016, eq. 19).";
constexpr const char* Model_stiffness_min = "k_min, shape (6,): N/m (3), Nm/rad (3) (Racca et al., IROS 2016, eq. 20).";
constexpr const char* Model_stiffness_max = "k_max, shape (6,): N/m (3), Nm/rad (3) (Racca et al., IROS 2016, eq. 20).";
constexpr const char* Model_damping = "d_c, shape (6,): normalised damping ratios (Racca et al., IROS 2016, eq. 14).";
constexpr const char* Model_training =
    "For a model from train(): a dict (demos, min_samples, max_samples, period, chosen, candidates: one dict per "
    "state count tried with its BIC, contact: one dict per force axis); None for a loaded model.";

constexpr const char* Step = R"(One control step's output (Racca et al., IROS 2016, eq. 8-14, 20): arrays are copies.)";
constexpr const char* Step_belief = "h, shape (N,): the belief over the states (Racca et al., IROS 2016, eq. 8).";
constexpr const char* Step_position = "x*, shape (3,): the commanded position, m (Racca et al., IROS 2016, eq. 12).";
constexpr const char* Step_orientation =
    "q*, shape (4,): the commanded orientation, w first (Racca et al., IROS 2016, eq. 13).";
constexpr const char* Step_wrench =
    "F_cmd, shape (6,): the feed-forward wrench the tool exerts, N and Nm (Racca et al., IROS 2016, eq. 11, 14).";
constexpr const char* Step_force =
    "f*, shape (6,): the feed-forward force (eq. 11 and the force options) before the injected damping adds to the "
    "wrench; zero beyond the model's force axes (Racca et al., IROS 2016, eq. 11).";
constexpr const char* Step_stiffness =
    "k_c, shape (6,): the commanded stiffness, N/m (3), Nm/rad (3) (Racca et al., IROS 2016, eq. 20).";
constexpr const char* Step_damping = "d_c, shape (6,): the normalised damping ratios (Racca et al., IROS 2016, eq. 14).";
constexpr const char* Step_status =
    "Status bits: STATUS_LOST_TRACK 1, STATUS_BELIEF_HELD 2, STATUS_BAD_MEASUREMENT 4, STATUS_NOT_READY 8; 0 is ok.";

constexpr const char* Skill = R"(A skill running a model step by step, as the board's controller does.

Skill(model, **options): options as `incontact replay` takes them, with '_' for '-':
belief="ends"|"occupancy" (eq. 8), conditioning="separate"|"joint" (eq. 11),
initial_segment="standard"|"printed", stiffness_law="compliant"|"printed"|"constant" (eq. 20),
integrate="measured"|"commanded" (eq. 12), conditioning_radius=R (eq. 9-11); see
skill_options(). Poses are (7,) arrays x, y, z, qw, qx, qy, qz (m, w-first unit quaternion).)";
constexpr const char* Skill_init = "Skill(model, **options): loads the model with the options; ValueError on a bad one.";
constexpr const char* Skill_reset =
    "reset(pose): starts the belief at the first measured pose (Racca et al., IROS 2016, eq. 6). "
    "ValueError for a wrong shape, a non-finite value or a non-unit quaternion.";
constexpr const char* Skill_step =
    "step(pose, wrench=None) -> Step: one control period: belief (eq. 6-8), regression (eq. 9-11), "
    "commanded pose (eq. 12-13), wrench and stiffness (eq. 14, 20) (Racca et al., IROS 2016). wrench: the "
    "measured (fx, fy, fz[, tx, ty, tz]) the contact options read (docs/method.md, 'Measured contact'); "
    "None: no contact measured. ValueError for bad input.";
constexpr const char* Skill_model = "The model the skill runs.";

constexpr const char* load_model =
    "load_model(path) -> Model: reads and validates a model file; ValueError 'PATH: line L: field ...' on error.";
constexpr const char* replay = R"(replay(model, poses, **options) -> dict of arrays.

Runs a new Skill(model, **options) over the poses, one step each, with the GIL released:
what `incontact replay` computes, bit for bit. poses: an (T, 7) array x, y, z, qw, qx, qy, qz
(10 or 13 columns: with the measured force fx, fy, fz and torque) or a dict with 'position'
(T, 3), 'quaternion' (T, 4) and optionally 'force', 'torque' (T, 3) (a demonstration dict will
do): the measured wrench the contact options read, as replay reads a file's fx, fy, fz.
Returns belief (T, N), position (T, 3), orientation (T, 4), wrench (T, 6), stiffness (T, 6),
damping (T, 6), force (T, 6: f*, the wrench without the injected damping) and status (T,) uint8
(Racca et al., IROS 2016, eq. 8-14, 20).)";
constexpr const char* train = R"(train(demos, states=10, progress=None, **options) -> Model.

Trains the HSMM by EM (Racca et al., IROS 2016, eq. 1-5), the contact model (eq. 15-18) and
eta (eq. 19), as `incontact train` does, with the GIL released. demos: a list, one entry per
demonstration, each an (T, 11) array t, x, y, z, qw, qx, qy, qz, fx, fy, fz ((T, 14) with
tx, ty, tz) or a dict of t (T,), position (T, 3), quaternion (T, 4), force (T, 3)[, torque
(T, 3)]. They pass the checks of the CSV reader (docs/demo-format.md): a ValueError names the
demonstration, the row and the column. states: 1..20 or "auto" (the lowest BIC over
states_min..states_max). options: those of `incontact train` with '_' for '-'
(train_options()); flags take True. progress: called with each progress line.)";
constexpr const char* evaluate = R"(evaluate(demos, states=10, contact_force=5.0, **options) -> dict.

Leave-one-out, as `incontact evaluate` (docs/training.md, "Evaluation"): fold k trains on every
demonstration but the k-th and replays the k-th's poses and wrench through the skill, with the
GIL released. demos: a path (str or os.PathLike: a CSV file or a directory of them), a list of
paths, or a list of arrays and dicts as train() takes them (at least 2). options: those of
train() and of Skill(), by keyword. contact_force: measured contact is |f| above it (N).
Returns folds (a list: per fold demo, model, contact_states (1-based), the figures of the CSV,
and the series time (T,), measured, command, elapsed, normalised, state_mean (T, 3), belief (T,
N), contact_belief (T,)), mean (each figure's mean over the folds), table and csv (the text the
command prints and writes).)";
constexpr const char* export_header = R"(export_header(model, path, name=None, scalar="float", capacity=0) -> dict.

Writes the model as a C++ header of constexpr arrays for a firmware build, as `incontact
export` does (docs/porting.md); name defaults to the header's file stem. Returns scalar,
states, t_max, capacity and force_dim.)";
constexpr const char* skill_options =
    "The keyword options Skill() and replay() take (those of `incontact replay`), as a dict keyword ->\n"
    "'meaning (values; default D)', the defaults those of SkillOptions{} (docs/method.md, \"Skill options\").";
constexpr const char* train_options =
    "The keyword options train() takes (those of `incontact train`), as a dict keyword ->\n"
    "'meaning (values; default D)' (docs/training.md, \"Options\").";

}  // namespace incontact::python::doc
