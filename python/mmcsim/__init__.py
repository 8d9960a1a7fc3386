"""mmcsim: the moving-mass multirotor simulator, from Python.

ctypes over libmmcsim (include/mmcsim/mmcsim.h); no compiled extension.  numpy for bulk data;
pandas, when installed, for run()'s table.

    import mmcsim
    with mmcsim.Sim("scenarios/flight_steps.yaml", Kp_out=1.4) as sim:
        sim.set_ref("pitch_deg", 5)
        sim.step(1000)                  # 10 s of 100 Hz controller ticks
        print(sim.time, sim.get("pitch_deg"))
        log = sim.run()                 # the rest of the run: {column: numpy array}
        print(sim.summary["steps"][0])

The library is found, in this order, at $MMCSIM_LIB, next to this package (an installed prefix:
PREFIX/lib/python3/dist-packages/mmcsim -> PREFIX/lib), in the source tree's build/, and on the
loader's path.
"""
import ctypes as _C
import ctypes.util as _cu
import json as _json
import os as _os

import numpy as _np

__all__ = ["Sim", "Controller", "MmcsimError", "CtlInput", "CtlOutput", "MASSES", "ROTORS", "library_path"]


class MmcsimError(RuntimeError):
    """A failure of libmmcsim: the message names the file, the field and the allowed range."""


def _candidates():
    env = _os.environ.get("MMCSIM_LIB")
    if env:
        yield env
    here = _os.path.dirname(_os.path.abspath(__file__))
    for up in ("../../..", "../../../.."):  # PREFIX/lib/python3/dist-packages/mmcsim, PREFIX/lib/python3.X/site-packages/mmcsim
        yield _os.path.normpath(_os.path.join(here, up, "libmmcsim.so.0"))
    yield _os.path.normpath(_os.path.join(here, "../../build/libmmcsim.so.0"))  # the source tree: python/mmcsim
    found = _cu.find_library("mmcsim")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        if _os.path.sep in path and not _os.path.exists(path):
            tried.append(path)
            continue
        try:
            return _C.CDLL(path), path
        except OSError as e:
            tried.append(f"{path} ({e})")
    raise ImportError("mmcsim: libmmcsim.so.0 not found (set MMCSIM_LIB); tried: " + ", ".join(tried))


_lib, library_path = _load()

_P = _C.c_void_p
_D = _C.c_double
_I = _C.c_int
_S = _C.c_char_p
_DP = _C.POINTER(_C.c_double)


# ---- the controller ABI (mmcsim/controller.h) ----

MASSES = 1
ROTORS = 2
CONTROLLER_ABI_VERSION = 1


class CtlParam(_C.Structure):
    _fields_ = [("name", _S), ("value", _D)]


class CtlConfig(_C.Structure):
    _fields_ = [("T_s", _D), ("vehicle", _C.POINTER(CtlParam)), ("n_vehicle", _I),
                ("params", _C.POINTER(CtlParam)), ("n_params", _I), ("height_locked", _I), ("yaw_locked", _I)]


class CtlInput(_C.Structure):
    _fields_ = [("t_s", _D), ("euler_rad", _D * 3), ("rate_b_rad_s", _D * 3), ("pos_w_m", _D * 3),
                ("vel_w_m_s", _D * 3), ("mass_pos_m", _D * 4), ("omega_rad_s", _D * 4),
                ("ref_euler_rad", _D * 3), ("ref_height_m", _D)]


class CtlOutput(_C.Structure):
    _fields_ = [("mass_ref_m", _D * 4), ("omega_ref_rad_s", _D * 4), ("rate_ref_rad_s", _D * 2)]


_INIT = _C.CFUNCTYPE(_P, _C.POINTER(CtlConfig), _P, _C.c_void_p, _C.c_size_t)
_RESET = _C.CFUNCTYPE(None, _P)
_UPDATE = _C.CFUNCTYPE(None, _P, _C.POINTER(CtlInput), _C.POINTER(CtlOutput))
_DESTROY = _C.CFUNCTYPE(None, _P)


class CtlTable(_C.Structure):
    _fields_ = [("abi_version", _I), ("name", _S), ("outputs", _C.c_uint), ("init", _INIT), ("reset", _RESET),
                ("update", _UPDATE), ("destroy", _DESTROY)]


class Controller:
    """A controller in Python, called by the simulation every tick (T_s) through the C ABI of
    mmcsim/controller.h.  Subclass it: set `outputs` (MASSES, ROTORS or both: what update writes;
    the rest comes from the built-in `mmc` controller) and define update(inp, out), where inp is a
    CtlInput (inp.euler_rad[1] is the pitch, rad; inp.rate_b_rad_s, inp.ref_euler_rad, ...) and out a
    CtlOutput holding zeros (out.mass_ref_m[0] = x1, ...).  init(T_s, vehicle, params) gets the
    controller period, the run's parameters and the params given to Sim(controller_params=...) as
    dicts; reset() is called at t = 0 and at every Sim.reset()."""

    name = "python"
    outputs = MASSES

    def init(self, T_s, vehicle, params):
        pass

    def reset(self):
        pass

    def update(self, inp, out):
        raise NotImplementedError

    def _table(self, params):
        errors = []

        def c_init(cfg, user, err, errsz):
            try:
                c = cfg.contents
                vehicle = {c.vehicle[i].name.decode(): c.vehicle[i].value for i in range(c.n_vehicle)}
                self.init(c.T_s, vehicle, dict(params))
                return 1  # the state is this object: any non-NULL handle
            except Exception as e:  # the message goes back through err
                msg = f"{type(e).__name__}: {e}".encode()[: errsz - 1]
                _C.memmove(err, msg + b"\0", len(msg) + 1)
                return None

        def c_reset(state):
            self.reset()

        def c_update(state, inp, out):
            try:
                self.update(inp.contents, out.contents)
            except Exception as e:  # NaN commands stop the run, naming the controller
                errors.append(e)
                for i in range(4):
                    out.contents.mass_ref_m[i] = float("nan")
                    out.contents.omega_ref_rad_s[i] = float("nan")

        self._callbacks = (_INIT(c_init), _RESET(c_reset), _UPDATE(c_update), _DESTROY())
        self._errors = errors
        self._name = self.name.encode()
        return CtlTable(CONTROLLER_ABI_VERSION, self._name, self.outputs, *self._callbacks)


# ---- the C API ----

def _fn(name, res, *args):
    f = getattr(_lib, name)
    f.restype = res
    f.argtypes = list(args)
    return f


_open = _fn("mmcsim_open", _P, _S, _C.POINTER(_S), _I, _C.c_char_p, _C.c_size_t)
_open_ctl = _fn("mmcsim_open_controller", _P, _S, _C.POINTER(_S), _I, _C.POINTER(CtlTable), _P, _C.c_char_p,
                _C.c_size_t)
_step = _fn("mmcsim_step", _I, _P, _I)
_reset = _fn("mmcsim_reset", _I, _P)
_time = _fn("mmcsim_time", _D, _P)
_get = _fn("mmcsim_get", _I, _P, _S, _DP)
_set_ref = _fn("mmcsim_set_ref", _I, _P, _S, _D)
_status = _fn("mmcsim_status", _S, _P)
_close = _fn("mmcsim_close", None, _P)
_ncol = _fn("mmcsim_column_count", _I, _P)
_colname = _fn("mmcsim_column_name", _S, _P, _I)
_colunit = _fn("mmcsim_column_unit", _S, _P, _I)
_get_row = _fn("mmcsim_get_row", _I, _P, _DP, _I)
_step_rows = _fn("mmcsim_step_rows", _I, _P, _I, _DP, _I, _C.POINTER(_I))
_set_force = _fn("mmcsim_set_force", _I, _P, _DP, _DP)
_summary = _fn("mmcsim_summary_json", _S, _P)
_get_param = _fn("mmcsim_get_param", _I, _P, _S, _DP)
_analyze = _fn("mmcsim_analyze_json", _P, _P, _C.POINTER(_S), _I, _C.c_char_p, _C.c_size_t)
_free = _fn("mmcsim_free", None, _P)


def _num(v):
    """A --set value: the digits that read back (repr), booleans as 0/1."""
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, (int, _np.integer)):
        return str(int(v))
    return repr(float(v))


def _sets(params):
    items = [f"{k}={_num(v)}".encode() for k, v in params.items()]
    arr = (_S * max(1, len(items)))(*items)
    return arr, len(items)


class Sim:
    """One simulation of a scenario file, opened as `mmcsim run` opens it, with params as its
    `--set NAME=VALUE` overrides (Sim("flight_steps.yaml", Kp_out=1.4, z_m=0)).  controller: a
    Controller driving the vehicle in place of the scenario's, with controller_params for its
    init.  Distinct Sims may be used from distinct threads."""

    def __init__(self, scenario, controller=None, controller_params=None, **params):
        self._s = None
        self._controller = controller
        arr, n = _sets(params)
        err = _C.create_string_buffer(2048)
        path = _os.fspath(scenario).encode()
        if controller is None:
            s = _open(path, arr, n, err, len(err))
        else:
            self._table = controller._table(controller_params or {})
            s = _open_ctl(path, arr, n, _C.byref(self._table), None, err, len(err))
        if not s:
            raise MmcsimError(err.value.decode())
        self._s = s
        self.columns = [_colname(s, i).decode() for i in range(_ncol(s))]
        self.units = [_colunit(s, i).decode() for i in range(_ncol(s))]
        self._index = {c: i for i, c in enumerate(self.columns)}
        self._row = _np.zeros(len(self.columns))
        self._rowp = self._row.ctypes.data_as(_DP)
        self._v = _D()

    # ---- stepping ----
    def _check(self, rc):
        if rc < 0:
            raise MmcsimError(self.status)
        errs = getattr(self._controller, "_errors", None)
        if errs:
            e = errs[0]
            errs.clear()
            raise MmcsimError(f"the controller raised {type(e).__name__}: {e} ({self.status})") from e
        return rc

    def step(self, n_ticks=1):
        """Advance by n_ticks controller ticks: 0 while the run goes on, 1 once it has ended
        (status says how); MmcsimError on a failure."""
        return self._check(_step(self._s, int(n_ticks)))

    def reset(self):
        """Back to t = 0 and the initial state, the schedule's references, no force."""
        self._check(_reset(self._s))

    @property
    def time(self):
        """Simulated time of the last tick, s."""
        return _time(self._s)

    @property
    def status(self):
        """'running', 'ok', or why the run stopped."""
        return _status(self._s).decode()

    # ---- reading ----
    def get(self, name):
        """A log column of the last tick by its name (sim.columns)."""
        if _get(self._s, name.encode(), _C.byref(self._v)) != 0:
            raise KeyError(f"no log column {name!r} (columns: {' '.join(self.columns)})")
        return self._v.value

    def row(self):
        """Every column of the last tick, one numpy array in the order of sim.columns (a view
        overwritten by the next call: copy it to keep it)."""
        _get_row(self._s, self._rowp, len(self._row))
        return self._row

    def param(self, name):
        """A parameter of this run (`mmcsim params` names), after params: and the overrides."""
        if _get_param(self._s, name.encode(), _C.byref(self._v)) != 0:
            raise KeyError(f"no parameter {name!r}")
        return self._v.value

    def run(self, n_ticks=None, chunk=1000):
        """Step to the end (or n_ticks more) and return the log from the current tick on: a pandas
        DataFrame when pandas is installed, else {column: numpy array}.  From a fresh Sim that is
        log.csv's content."""
        blocks = [self.row().copy()[None, :]]
        left = n_ticks if n_ticks is not None else float("inf")
        rc = 0
        nc = len(self.columns)
        while rc == 0 and left > 0:
            k = int(min(chunk, left))
            buf = _np.empty((k, nc))
            n = _I()
            rc = self._check(_step_rows(self._s, k, buf.ctypes.data_as(_DP), nc, _C.byref(n)))
            blocks.append(buf[: n.value])
            left -= k
        data = _np.concatenate(blocks)
        cols = {c: data[:, i].copy() for i, c in enumerate(self.columns)}
        try:
            import pandas
        except ImportError:
            return cols
        return pandas.DataFrame(cols)

    @property
    def summary(self):
        """The summary of the ended run (summary.json's object) as a dict, None before the end."""
        s = _summary(self._s)
        return _json.loads(s) if s else None

    # ---- acting ----
    def set_ref(self, key, value):
        """Hold a reference (roll_deg, pitch_deg, yaw_deg, height_m) from the next tick on."""
        if _set_ref(self._s, key.encode(), float(value)) != 0:
            raise MmcsimError(self.status)

    def set_force(self, force_w_n=(0.0, 0.0, 0.0), torque_w_n_m=(0.0, 0.0, 0.0)):
        """A force (N) and torque (N m), world frame, on the vehicle's rigid body until set again."""
        f = (_D * 3)(*map(float, force_w_n))
        t = (_D * 3)(*map(float, torque_w_n_m))
        if _set_force(self._s, f, t) != 0:
            raise MmcsimError(self.status)

    def analyze(self, **params):
        """The paper's linear analysis (`mmcsim analyze --json`) of this run's parameters with params
        changed, as a dict."""
        return _analysis(self._s, params)

    # ---- lifetime ----
    def close(self):
        if self._s:
            _close(self._s)
            self._s = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def __del__(self):
        self.close()


def _analysis(sim_handle, params):
    arr, n = _sets(params)
    err = _C.create_string_buffer(2048)
    p = _analyze(sim_handle, arr, n, err, len(err))
    if not p:
        raise MmcsimError(err.value.decode())
    try:
        return _json.loads(_C.string_at(p).decode())
    finally:
        _free(p)

