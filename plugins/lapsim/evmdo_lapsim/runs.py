"""One run over a track (thesis 3.3): its speed profile and its energy per segment, solved by the
compiled kernel (with its per-segment record, or for its totals only, the record built when read) or
by the numpy reference; a running lap merged into the standing lap it starts from."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from evmdo.contracts import Trace

from . import kernel, kernel_lap
from .energy import JOULE_PER_WH, JoinedEnergy, LaterEnergy, SegmentEnergy, joined, segment_energy as reference_segment_energy, tail
from .envelope import Performance
from .sag import with_pack_losses
from .solver import SpeedProfile, speed_profile


@dataclass
class Run:
    """One solved run over a track: speeds, envelopes and energy per segment."""

    lengths_m: np.ndarray
    curvature_1pm: np.ndarray
    profile: SpeedProfile
    energy: SegmentEnergy
    auxiliary_power_W: float = 0.0
    kernel_arrays: tuple | None = None   # the compiled kernel's own output (``kernel.solve_run``), when it solved the run
    joins: Run | None = None  # the earlier run whose segments this one's are from their join on (kernel_arrays: the head's)
    # solved for its totals only (``kernel.solve_totals``): its compact book (a later run merges into it), and
    # how to solve it again with its record (``recorded``); kernel_arrays' per-wheel and per-segment entries are None
    book: np.ndarray | None = field(default=None, repr=False)
    again: Callable[[], Run] | None = field(default=None, repr=False, compare=False)

    def recorded(self) -> Run:
        """This run with its per-segment record: itself, or (solved for its totals only) the same run solved again, once."""
        if self.again is None:
            return self
        if "_recorded" not in self.__dict__:
            self.__dict__["_recorded"] = self.again()
        return self.__dict__["_recorded"]

    @cached_property
    def time_s(self) -> float:
        if self.kernel_arrays is not None:
            return float(self.kernel_arrays[5][kernel_lap.TOTAL_TIME])
        return float(self.energy.time_s.sum())

    @cached_property
    def _totals_Wh(self) -> tuple[float, float, float]:
        """Battery out, battery in and drag of the run, Wh (summed once: the endurance reads them per lap)."""
        if self.kernel_arrays is not None:
            totals = self.kernel_arrays[5]
            return (float(totals[kernel_lap.TOTAL_OUT_J]) / JOULE_PER_WH, float(totals[kernel_lap.TOTAL_IN_J]) / JOULE_PER_WH,
                    float(totals[kernel_lap.TOTAL_DRAG_J]) / JOULE_PER_WH)
        return (self.energy.total_Wh("battery_out_J"), self.energy.total_Wh("battery_in_J"), self.energy.total_Wh("drag_J"))

    def auxiliary_Wh(self) -> float:
        """Energy the auxiliary loads draw over the run, Wh."""
        return self.auxiliary_power_W * self.time_s / JOULE_PER_WH

    def drawn_Wh(self) -> float:
        """Energy drawn from the accumulator: traction plus auxiliary loads, Wh."""
        return self._totals_Wh[0] + self.auxiliary_Wh()

    def regenerated_Wh(self) -> float:
        return self._totals_Wh[1]

    def drag_Wh(self) -> float:
        return self._totals_Wh[2]

    def net_energy_Wh(self) -> float:
        out_Wh, in_Wh, _ = self._totals_Wh
        return out_Wh - in_Wh + self.auxiliary_Wh()

    def trace(self) -> Trace:
        distance = np.concatenate([[0.0], np.cumsum(self.lengths_m)])
        pad = lambda values: np.append(values, values[-1]).tolist()  # noqa: E731 - per-node from per-segment
        return Trace(distance_m=distance.tolist(), speed_mps=self.profile.speed_mps.tolist(),
                     steady_state_speed_mps=self.profile.steady_state_mps.tolist(),
                     braking_speed_mps=self.profile.braking_mps.tolist(),
                     ax_mps2=pad(self.energy.ax_mps2), ay_mps2=pad(self.energy.ay_mps2))


def regeneration_cap_W(performance: Performance) -> float:
    """Largest battery power regeneration may return (see ``regeneration_limit`` in vehicle.yaml)."""
    vehicle = performance.vehicle
    if vehicle.chassis.regeneration_limit == "power_limit":
        return performance.power_limit_W
    return vehicle.battery.charge_power_W


def _compiled_run(performance: Performance, lengths: np.ndarray, curvature: np.ndarray, start_speed_mps: float,
                  closed: bool, merge: Run | None) -> Run:
    """One run solved by the kernel in a single call (``kernel_lap.solve``); the same Run as the reference's."""
    solved = kernel.solve_run(performance, lengths, curvature, start_speed_mps, closed, regeneration_cap_W(performance),
                              None if merge is None else _merge_arrays(merge))
    speeds, steady, envelope, wheels, segments, _ = solved  # a merged run's per-segment arrays: its head's
    wheels, rows = wheels.transpose(1, 2, 0), segments.T  # [3, 4, n] and [10, n] views of the segment-major arrays
    if merge is not None:  # the envelopes are the earlier run's, as in the reference
        steady, envelope = merge.profile.steady_state_mps, merge.profile.braking_mps
    vehicle = performance.vehicle
    energy = SegmentEnergy(time_s=rows[kernel_lap.TIME], ax_mps2=rows[kernel_lap.AX], ay_mps2=rows[kernel_lap.AY],
                           wheel_force_N=wheels[0], motor_torque_Nm=wheels[1], motor_speed_rpm=wheels[2],
                           battery_out_J=rows[kernel_lap.OUT_J], battery_in_J=rows[kernel_lap.IN_J],
                           drag_J=rows[kernel_lap.DRAG_J], rolling_J=rows[kernel_lap.ROLLING_J],
                           friction_brake_J=rows[kernel_lap.FRICTION_J],
                           pack_loss_J=rows[kernel_lap.PACK_J] if vehicle.voltage_dependent else None)
    return Run(lengths_m=lengths, curvature_1pm=curvature,
               profile=SpeedProfile(speed_mps=speeds, steady_state_mps=steady, braking_mps=envelope),
               energy=energy if merge is None else JoinedEnergy(energy, merge.energy),
               auxiliary_power_W=vehicle.auxiliary_power_W, kernel_arrays=solved, joins=merge)


def _merge_arrays(run: Run) -> tuple:
    """What ``kernel.solve_run`` takes of the run a later one merges into: speeds, caps, envelope, then its segments in full."""
    assert run.kernel_arrays is not None
    return (*run.kernel_arrays[:3], *_segment_arrays(run))


def _segment_arrays(run: Run) -> tuple[np.ndarray, np.ndarray]:
    """A compiled run's per-wheel [n, 3, 4] and per-segment [n, 10] arrays in full (a merged run's tail from the run it joins)."""
    assert run.kernel_arrays is not None
    wheels, segments = run.kernel_arrays[3], run.kernel_arrays[4]
    if run.joins is None:
        return wheels, segments
    earlier_wheels, earlier_segments = _segment_arrays(run.joins)
    head = wheels.shape[0]
    return np.concatenate([wheels, earlier_wheels[head:]]), np.concatenate([segments, earlier_segments[head:]])


def _totals_run(performance: Performance, lengths: np.ndarray, curvature: np.ndarray, start_speed_mps: float, closed: bool,
                merge: Run | None, book: np.ndarray | None) -> Run:
    """The compiled run's speeds and totals without its per-segment record (built when first read: ``Run.recorded``).

    A closed lap keeps its compact book: that is what a running lap merges into. ``book``: the
    earlier run's, in full.
    """
    cap = regeneration_cap_W(performance)
    speeds, steady, envelope, totals, own_book = kernel.solve_totals(
        performance, lengths, curvature, start_speed_mps, closed, cap,
        None if merge is None else (*merge.kernel_arrays[:3], book), keep_book=closed)  # type: ignore[index]
    profile_steady, profile_envelope = (steady, envelope) if merge is None else (merge.profile.steady_state_mps,
                                                                                 merge.profile.braking_mps)

    def again() -> Run:
        return _compiled_run(performance, lengths, curvature, start_speed_mps, closed, None if merge is None else merge.recorded())

    run = Run(lengths_m=lengths, curvature_1pm=curvature,
              profile=SpeedProfile(speed_mps=speeds, steady_state_mps=profile_steady, braking_mps=profile_envelope),
              energy=LaterEnergy(lambda: run.recorded().energy), auxiliary_power_W=performance.vehicle.auxiliary_power_W,
              kernel_arrays=(speeds, steady, envelope, None, None, totals), joins=merge,
              book=own_book if closed else None, again=again)
    return run


def _full_book(run: Run) -> np.ndarray | None:
    """A totals-only run's compact book over all its segments (a merged run's tail from the run it joins), or None."""
    if run.book is None:
        return None
    if run.joins is None:
        return run.book
    earlier = _full_book(run.joins)
    return None if earlier is None else np.concatenate([run.book, earlier[run.book.shape[0]:]])


def solve_run(performance: Performance, track, start_speed_mps: float, closed: bool, merge: Run | None = None,
              record: bool = True) -> Run:
    """One run over ``track``. ``record`` False (compiled): its per-segment record is left until read (a study reads the totals)."""
    lengths = np.ascontiguousarray(track.segment_length_m, dtype=float)
    curvature = np.ascontiguousarray(track.curvature_1pm, dtype=float)
    if performance.compiled and not record:
        book = None if merge is None else _full_book(merge)
        if merge is None or book is not None:
            return _totals_run(performance, lengths, curvature, float(start_speed_mps), closed, merge, book)
    if merge is not None:
        merge = merge.recorded()
    if performance.compiled and (merge is None or merge.kernel_arrays is not None):
        return _compiled_run(performance, lengths, curvature, float(start_speed_mps), closed, merge)
    profile = speed_profile(performance, lengths, curvature, start_speed_mps, closed, merge.profile if merge else None)
    cap = regeneration_cap_W(performance)
    vehicle = performance.vehicle
    bookkeeping = kernel.segment_energy if performance.compiled else reference_segment_energy

    def segment_energy(*arguments) -> SegmentEnergy:
        energy = bookkeeping(*arguments)
        if not vehicle.voltage_dependent:  # the thesis's reading: no sag, bit-identical to it
            return energy
        return with_pack_losses(energy, vehicle.auxiliary_power_W, vehicle.pack_open_circuit_V, vehicle.pack_resistance_ohm)

    if merge is None:
        energy = segment_energy(performance.vehicle, profile.speed_mps, lengths, curvature, cap)
    else:  # after the merge point the two runs are identical: reuse the earlier run's segments
        differs = np.nonzero(profile.speed_mps != merge.profile.speed_mps)[0]
        joined_at = int(differs[-1]) + 1 if differs.size else 0
        head = segment_energy(performance.vehicle, profile.speed_mps[: joined_at + 1], lengths[:joined_at],
                              curvature[:joined_at], cap)
        energy = joined(head, tail(merge.energy, joined_at))
    return Run(lengths_m=lengths, curvature_1pm=curvature, profile=profile, energy=energy,
               auxiliary_power_W=performance.vehicle.auxiliary_power_W)
