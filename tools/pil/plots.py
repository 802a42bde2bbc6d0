"""Plots of a run (PNG): body rates, spin estimate against truth, dipole commands, field."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

RAD2DEG = 180.0 / np.pi


def _get(d, k):
    return np.asarray(d[k], dtype=float) if k in d else None


def _band(ax, t_h, sigma, color, k=3.0, lw=0.8):
    """Dashed +-k sigma envelope."""
    for sgn in (1.0, -1.0):
        ax.plot(t_h, sgn * k * sigma, lw=lw, ls="--", color=color)


def _series(tl, col):
    t = _get(tl, "t_s")
    x = _get(tl, col)
    if x is None:
        return None, None
    m = ~np.isnan(x)
    return t[m], x[m]


def _save(fig, pdir, name, suptitle, made):
    fig.suptitle(suptitle)
    fig.tight_layout()
    p = os.path.join(pdir, name)
    fig.savefig(p, dpi=110)
    plt.close(fig)
    made.append(p)


def _mode_panel(ax, telem):
    """Mode timeline from telemetry (TLM_A.MODE) against simulation time in hours."""
    tm, md = _series(telem, "TLM_A.MODE")
    if tm is not None:
        ax.step(tm / 3600.0, md, where="post", lw=1.1)
    ax.set_yticks([1, 2, 3, 4, 5])
    ax.set_yticklabels(["Acq", "Prec", "Spin", "Normal", "Idle"])
    ax.set_ylabel("mode (telemetry)")
    ax.set_xlabel("simulation time [h]")
    ax.grid(alpha=0.3)


def make_plots(out_dir, truth, telem, title):
    pdir = os.path.join(out_dir, "plots")
    os.makedirs(pdir, exist_ok=True)
    made = []
    t = _get(truth, "t_s")
    th = t / 3600.0

    # 1. body rates (truth)
    fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for k, lab in (("wx", "ω_x"), ("wy", "ω_y"), ("wz", "ω_z")):
        ax[0].plot(th, _get(truth, k) * RAD2DEG, label=lab, lw=0.8)
    ax[0].set_ylabel("body rate [deg/s]")
    ax[0].legend(loc="upper right")
    ax[0].grid(alpha=0.3)
    ax[1].semilogy(th, np.maximum(_get(truth, "w_transverse") * RAD2DEG, 1e-5), lw=0.8, label="|ω⊥| truth")
    ax[1].set_ylabel("transverse rate [deg/s]")
    ax[1].set_xlabel("simulation time [h]")
    ax[1].grid(alpha=0.3, which="both")
    ax[1].legend(loc="upper right")
    _save(fig, pdir, "rates.png", f"{title}: body rates (simulator truth)", made)

    # 2. spin estimate vs truth
    ts, ws = _series(telem, "TLM_A.SPIN_RATE_EST")
    fig, ax = plt.subplots(figsize=(10, 4.5))
    ax.plot(th, _get(truth, "wz"), lw=1.0, label="ω_z truth")
    if ts is not None:
        ax.plot(ts / 3600.0, ws, lw=0.8, label="Ω̂ flight estimate (TLM_A.SPIN_RATE_EST)")
    ax.set_ylabel("spin rate [rad/s]")
    ax.set_xlabel("simulation time [h]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best")
    _save(fig, pdir, "spin.png", f"{title}: spin-rate estimate vs truth", made)

    # 3. dipole commands
    fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for k in ("MX", "MY", "MZ"):
        tt, x = _series(telem, f"TLM_DIPOLE.{k}")
        if tt is not None:
            ax[0].plot(tt / 3600.0, x, lw=0.5, label=f"{k} commanded (telemetry)")
    ax[0].set_ylabel("dipole [A·m²]")
    ax[0].legend(loc="upper right", fontsize=8)
    ax[0].grid(alpha=0.3)
    mag = np.sqrt(sum(_get(truth, k) ** 2 for k in ("mx", "my", "mz")))
    ax[1].plot(th, mag, lw=0.6, label="|m| applied (truth)")
    ax[1].axhline(60.0, color="r", ls="--", lw=0.8, label="60 A·m² limit")
    ax[1].set_ylabel("|dipole| [A·m²]")
    ax[1].set_xlabel("simulation time [h]")
    ax[1].legend(loc="lower right", fontsize=8)
    ax[1].grid(alpha=0.3)
    _save(fig, pdir, "dipole.png", f"{title}: torque-rod dipole", made)

    # 4. field: truth vs flight's filtered field
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for k, tk in (("bx", "MAGX"), ("by", "MAGY"), ("bz", "MAGZ")):
        ax.plot(th, _get(truth, k) * 1e6, lw=0.8, label=f"{k} truth")
        tt, x = _series(telem, f"TLM_MAG.{tk}")
        if tt is not None:
            ax.plot(tt / 3600.0, x * 1e6, lw=0.5, ls="--", label=f"{tk} flight B_f")
    ax.set_ylabel("field [µT]")
    ax.set_xlabel("simulation time [h]")
    ax.grid(alpha=0.3)
    ax.legend(loc="upper right", fontsize=8, ncol=2)
    _save(fig, pdir, "field.png", f"{title}: magnetic field in body axes", made)
    # 5. Sun pointing (truth) and mode (telemetry)
    if _get(truth, "sun_angle_deg") is not None:
        fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
        ax[0].semilogy(th, np.maximum(_get(truth, "sun_angle_deg"), 1e-4), lw=0.7, label="+Z_B to Sun (truth)")
        ax[0].semilogy(th, np.maximum(_get(truth, "h_sun_angle_deg"), 1e-4), lw=0.7, label="H to Sun (truth)")
        ax[0].axhline(0.2, color="r", ls="--", lw=0.8, label="0.2 deg requirement")
        lit = _get(truth, "sunlit")
        if lit is not None:
            ax[0].fill_between(th, 1e-4, 200, where=lit < 0.5, color="0.85", step="mid", label="eclipse")
        ax[0].set_ylim(1e-3, 200)
        ax[0].set_ylabel("angle [deg]")
        ax[0].legend(loc="upper right", fontsize=8)
        ax[0].grid(alpha=0.3, which="both")
        _mode_panel(ax[1], telem)
        _save(fig, pdir, "pointing.png", f"{title}: Sun pointing and mode", made)
    # 6. overview (./pil demo): pointing error, spin rate, mode timeline on one page
    if _get(truth, "sun_angle_deg") is not None and _get(truth, "wz") is not None:
        fig, ax = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
        ax[0].semilogy(th, np.maximum(_get(truth, "sun_angle_deg"), 1e-4), lw=0.7)
        ax[0].axhline(0.2, color="r", ls="--", lw=0.8, label="0.2 deg (HESSI-3.2-R3)")
        ax[0].set_ylim(1e-3, 200)
        ax[0].set_ylabel("Sun pointing error [deg]\n(truth, +Z_B to Sun)")
        ax[0].legend(loc="upper right", fontsize=8)
        ax[0].grid(alpha=0.3, which="both")
        rpm = _get(truth, "wz") * 60.0 / (2 * np.pi)
        ax[1].plot(th, rpm, lw=0.7, label="w_z (truth)")
        ax[1].axhspan(13.0, 17.0, color="g", alpha=0.1, label="15 +/- 2 rpm (HESSI-3.2-R2)")
        ax[1].set_ylabel("spin rate [rpm]")
        ax[1].legend(loc="lower right", fontsize=8)
        ax[1].grid(alpha=0.3)
        _mode_panel(ax[2], telem)
        _save(fig, pdir, "overview.png", f"{title}: pointing, spin rate, modes", made)
    return made


def make_gro_plots(out_dir, truth, telem, title):
    """GRO run (simulator truth and decoded sensor registers): rates and attitude, wheels, torques, sensor
    presence. Returns the PNG paths."""
    pdir = os.path.join(out_dir, "plots")
    os.makedirs(pdir, exist_ok=True)
    made = []
    t = _get(truth, "t_s")
    th = t / 3600.0

    # 1. body rate and attitude quaternion (truth)
    fig, ax = plt.subplots(2, 1, figsize=(10, 7), sharex=True)
    for k in ("wx", "wy", "wz"):
        ax[0].plot(th, _get(truth, k) * RAD2DEG, lw=0.8, label=k)
    ax[0].set_ylabel("body rate [deg/s]")
    ax[0].legend(loc="upper right", fontsize=8)
    ax[0].grid(alpha=0.3)
    for k in ("qw", "qx", "qy", "qz"):
        ax[1].plot(th, _get(truth, k), lw=0.8, label=k)
    ax[1].set_ylabel("q_ib (body -> GCI)")
    ax[1].set_xlabel("simulation time [h]")
    ax[1].legend(loc="upper right", fontsize=8)
    ax[1].grid(alpha=0.3)
    _save(fig, pdir, "attitude.png", f"{title}: attitude and body rate (simulator truth)", made)

    # 2. wheels: truth speed and the speed from the tach counts on the bus
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for i in range(1, 5):
        ax.plot(th, _get(truth, f"ws{i}") * 30.0 / np.pi, lw=0.8, label=f"RW{i} truth")
        tt, n = _series(telem, f"TACH.TACH{i}_COUNT")
        if tt is not None and len(tt) > 1:
            dn = (np.diff(n) + 2048.0) % 4096.0 - 2048.0
            ax.plot(tt[1:] / 3600.0, dn / 60.0 / np.diff(tt) * 60.0, lw=0.5, ls="--", label=f"RW{i} from TACH")
    ax.set_ylabel("wheel speed [rpm]")
    ax.set_xlabel("simulation time [h]")
    ax.legend(loc="upper right", fontsize=7, ncol=2)
    ax.grid(alpha=0.3)
    _save(fig, pdir, "wheels.png", f"{title}: wheel speeds", made)

    # 3. external torques, each separately (GRO-2.2.5.5-R1)
    fig, ax = plt.subplots(figsize=(10, 4.5))
    for k, lab in (("tgg", "gravity gradient"), ("taero", "aerodynamic"), ("tsrp", "solar pressure"),
                   ("tmag", "torquers"), ("tres", "residual dipole"), ("tthr", "thrusters"), ("twhl", "wheels")):
        v = [_get(truth, f"{k}_{a}") for a in "xyz"]
        if any(x is None for x in v):
            continue
        mag = np.sqrt(v[0] ** 2 + v[1] ** 2 + v[2] ** 2)
        if np.any(mag > 0):
            ax.semilogy(th, np.maximum(mag, 1e-12), lw=0.7, label=lab)
    ax.set_ylabel("|torque| [N m]")
    ax.set_xlabel("simulation time [h]")
    ax.legend(loc="upper right", fontsize=8)
    ax.grid(alpha=0.3, which="both")
    _save(fig, pdir, "torques.png", f"{title}: external and wheel torques (truth)", made)

    # 4. sensor presence on the bus against truth shadow
    fig, ax = plt.subplots(figsize=(10, 4.5))
    sh = _get(truth, "shadow")
    if sh is not None:
        ax.fill_between(th, -0.5, 6.5, where=sh > 0.5, color="0.85", step="mid", label="shadow (truth)")
    rows = [("FSS.FSS_H1_PRS", "FSS1 present"), ("FSS.FSS_H2_PRS", "FSS2 present"),
            ("FHST1.FHST1_TRACK", "FHST1 track"), ("FHST2.FHST2_TRACK", "FHST2 track"),
            ("FHST1.FHST1_OCC", "FHST1 occulted"), ("FHST2.FHST2_OCC", "FHST2 occulted")]
    for i, (col, lab) in enumerate(rows):
        tt, x = _series(telem, col)
        if tt is not None:
            ax.step(tt / 3600.0, i + 0.8 * x, where="post", lw=0.6, label=lab)
    ax.set_yticks(range(len(rows)))
    ax.set_yticklabels([lab for _, lab in rows], fontsize=8)
    ax.set_xlabel("simulation time [h]")
    ax.grid(alpha=0.3)
    _save(fig, pdir, "sensors.png", f"{title}: Sun sensors and star trackers (bus)", made)

    # 5. OBC processed outputs against truth (when the OBC node ran)
    tw, wx = _series(telem, "OBC_TLM_RATE.W_X")
    if tw is not None and len(tw) > 1:
        fig, ax = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
        for a, k in zip("XYZ", ("wx", "wy", "wz")):
            tt, w = _series(telem, f"OBC_TLM_RATE.W_{a}")
            ax[0].plot(tt / 3600.0, w * RAD2DEG * 3600.0, lw=0.6, label=f"OBC W_{a}")
            ax[0].plot(th, _get(truth, k) * RAD2DEG * 3600.0, lw=0.6, ls="--", label=f"truth {k}")
        ax[0].set_ylabel("body rate [arcsec/s]")
        ax[0].legend(loc="upper right", fontsize=7, ncol=2)
        ax[0].grid(alpha=0.3)
        for a, k in zip("XYZ", ("bx", "by", "bz")):
            tt, b = _series(telem, f"OBC_TLM_FIELD.BE_{a}")
            if tt is not None:
                ax[1].plot(tt / 3600.0, b * 1e5, lw=0.6, label=f"OBC BE_{a}")
            ax[1].plot(th, _get(truth, k) * 1e9, lw=0.6, ls="--", label=f"truth {k}")
        ax[1].set_ylabel("field, body [nT]")
        ax[1].legend(loc="upper right", fontsize=7, ncol=2)
        ax[1].grid(alpha=0.3)
        for u in (1, 2):
            tt, iv = _series(telem, f"OBC_TLM_STAR{u}.STAR{u}_IVASD")
            if tt is not None:
                ax[2].step(tt / 3600.0, 2 * (u - 1) + 0.8 * iv, where="post", lw=0.6, label=f"STAR{u} IVASD")
            tt, oc = _series(telem, f"OBC_TLM_OCCULT.OCSTAT{u}")
            if tt is not None:
                ax[2].step(tt / 3600.0, 2 * (u - 1) + 1 + 0.8 * oc, where="post", lw=0.6, label=f"OCSTAT{u}")
        ax[2].set_yticks([0, 1, 2, 3])
        ax[2].set_yticklabels(["FHST1 avg valid", "FHST1 occulted", "FHST2 avg valid", "FHST2 occulted"], fontsize=8)
        ax[2].set_xlabel("simulation time [h]")
        ax[2].grid(alpha=0.3)
        _save(fig, pdir, "obc.png", f"{title}: OBC processed outputs (telemetry) against truth", made)

    # 6. attitude determination (issue 6): estimate error on truth against the filter's own 3 sigma
    ta_, _ = _series(telem, "OBC_TLM_ASIG.AE_SIG_AX")
    if ta_ is not None and len(ta_) > 2:
        from . import criteria as crit
        ctx = {"truth": truth, "telemetry": telem}
        try:
            te, e, _ = crit.att_body_error(ctx)
        except ValueError:
            te = None
        if te is not None:
            fig, ax = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
            for i, a in enumerate("XYZ"):
                ax[0].plot(te / 3600.0, e[:, i], lw=0.6, label=f"error {a}", color=f"C{i}")
                ts, sg = _series(telem, f"OBC_TLM_ASIG.AE_SIG_A{a}")
                _band(ax[0], ts / 3600.0, sg, f"C{i}")
            ax[0].set_ylim(-40, 40)
            ax[0].set_ylabel("attitude error [arcsec]\n(dashed: +-3 sigma, filter)")
            ax[0].legend(loc="upper right", fontsize=8)
            ax[0].grid(alpha=0.3)
            tb_, _ = _series(telem, "OBC_TLM_THETB.THETB_X")
            if tb_ is not None:
                tt_ = _get(truth, "t_s")
                for i, (a, ch) in enumerate(zip("XYZ", (1, 3, 5))):
                    tb, th_ = _series(telem, f"OBC_TLM_THETB.THETB_{a}")
                    b = np.interp(tb, tt_, _get(truth, f"iru_b{ch}")) if _get(truth, f"iru_b{ch}") is not None else 0.0
                    ax[1].plot(tb / 3600.0, (th_ - b) / crit.ARCSEC, lw=0.8, color=f"C{i}",
                               label=f"THETB {a} - truth drift of channel {a}A")
                    ts, sg = _series(telem, f"OBC_TLM_BSIG.AE_SIG_B{a}")
                    _band(ax[1], ts / 3600.0, sg, f"C{i}", lw=0.6)
                ax[1].set_ylim(-0.05, 0.05)
                ax[1].set_ylabel("drift error [arcsec/s]\n(A channels; dashed +-3 sigma)")
                ax[1].legend(loc="upper right", fontsize=7)
                ax[1].grid(alpha=0.3)
            ts, sen = _series(telem, "OBC_TLM_AEST.AE_SENSOR")
            _, upd = _series(telem, "OBC_TLM_AEST.AE_UPDATE")
            if ts is not None:
                ax[2].plot(ts / 3600.0, np.where(upd > 0.5, sen + 1, 0), ".", ms=3, label="sensor updating (1 FHST1, 2 FHST2, 3 FSS; 0 none)")
            ax[2].set_yticks([0, 1, 2, 3])
            ax[2].set_xlabel("simulation time [h]")
            ax[2].legend(loc="upper right", fontsize=8)
            ax[2].grid(alpha=0.3)
            _save(fig, pdir, "attdet.png", f"{title}: ATTEST estimate error on truth and its covariance", made)
    return made
