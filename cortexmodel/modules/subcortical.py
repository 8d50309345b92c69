"""Subcortical and sensory behaviours: relays, the dorsal column nuclei, the red nucleus and
the spinal motoneurons (sections VI.7 and VI.8).

- ``relay`` (thalamic nuclei, basal ganglia, pons, cerebellar and collicular nodes): each
  emitted signal follows the gain-weighted mean activity of the inputs;
- ``dorsal_column``: passes the afferents, gated by area 5's and MI's filter signals ("a
  possible way to gate only anticipated sensory information", VI.8);
- ``red_nucleus``: the extrapyramidal route; its rubrospinal command is the cortical drive it
  receives (section VI.7.3: "non-fractionated finger movement is possible through
  corticorubral projections");
- ``spinal``: the final common path; it reports how much of the finger command arrives
  through the corticospinal tract (fractionated, virtual fingers) and how much through the
  rubrospinal tract (a whole-hand synergy), and the arm drive.
"""

from __future__ import annotations

from cortexmodel.modules.registry import AreaModule, clip01, register


@register("relay")
class Relay(AreaModule):
    """A relay: every emitted signal follows ``clip(2 * mean input activity)``."""

    def targets(self, inputs, world):
        value = clip01(2.0 * inputs.drive())
        return {name: value for name in self.emits}


@register("retina")
class Retina(AreaModule):
    """The retina: the retinal image is present while the object is in view."""

    def targets(self, inputs, world):
        return {"retinal_image": world.object_visible}


@register("receptors")
class Receptors(AreaModule):
    """Somatosensory receptors: afferent activity from the moving hand and from contact."""

    def targets(self, inputs, world):
        return {"somatosensory_afferents": max(world.kinesthetic_level, world.contact_level)}


@register("dorsal_column")
class DorsalColumn(AreaModule):
    """Dorsal column nuclei: afferents times ``(1 + gate) / 2``, the gate from area 5."""

    def targets(self, inputs, world):
        afferent = clip01(inputs.signal("somatosensory_afferents"))
        gate = clip01(inputs.signal("dorsal_column_gating"))
        value = afferent * 0.5 * (1.0 + gate)
        return {name: value for name in self.emits}


@register("red_nucleus")
class RedNucleus(AreaModule):
    """Red nucleus: the corticorubral copy of the grasp's motor commands (section VI.7.3).

    ``rubrospinal = clip(PM's arm command + MI's finger command)``: it parallels the
    corticospinal tract, so it stays active when MI is cut.
    """

    def targets(self, inputs, world):
        drive = inputs.signal("arm_command") + inputs.signal("motor_command_real_fingers")
        return {"rubrospinal_command": clip01(drive)}


@register("spinal")
class Spinal(AreaModule):
    """Spinal motoneurons: the finger and arm commands that reach the muscles.

    ``finger_corticospinal`` = MI's finger command along MI -> spinal; ``finger_rubrospinal``
    = the red nucleus's command; ``arm_drive`` = PM's arm command plus MI's direction signal.
    The corticospinal route, once it has recruited the finger motoneurons (largest value so
    far, ``corticospinal_peak``), overrides the rubrospinal synergy:
    ``whole_hand_synergy = clip(2 (rubrospinal - corticospinal_peak) - 1)``: it shows only
    when the rubrospinal drive exceeds the corticospinal by more than one half (Lawrence and
    Kuypers 1968: whole-hand grasping survives pyramidal lesions, fractionated movement does
    not). The synergy is undifferentiated: all fingers extend together during the transport
    and flex together (``synergy_flexion`` -> 1) once a pad touches (tactile input from SI)
    or PM reports the wrist located: the segmental grasp that the rubrospinal drive releases.

    ``avoidance = clip(2 (tactile input - area 5's gates))``: cutaneous input that area 5 has
    not gated into MI's loops (neither kinesthetic nor cutaneous gate open) triggers the
    avoidance reaction, a withdrawal of the hand (Denny-Brown 1966, section VI.3). With
    area 5 intact both inputs arrive at the same (light) gain and the gates cover any contact
    during the grasp, so it stays 0.
    """

    def __init__(self, spec, dt_s):
        super().__init__(spec, dt_s)
        self.parts = {"finger_corticospinal": 0.0, "finger_rubrospinal": 0.0, "arm_drive": 0.0,
                      "corticospinal_peak": 0.0, "whole_hand_synergy": 0.0,
                      "synergy_flexion": 0.0, "avoidance": 0.0}
        self._a = self._alpha

    def targets(self, inputs, world):
        cs = clip01(inputs.signal("motor_command_real_fingers"))
        rs = clip01(inputs.signal("rubrospinal_command"))
        arm = clip01(inputs.signal("arm_command") + 0.5 * inputs.signal("direction_signal"))
        tactile = inputs.mean_signal("vf_state_tactile")
        gates = inputs.signal("kinesthetic_gate") + inputs.signal("tactile_gate")
        flex = float(tactile > 0.1 or inputs.signal("wrist_location_peripersonal") > 0.5)
        for name, value in (("finger_corticospinal", cs), ("finger_rubrospinal", rs),
                            ("arm_drive", arm), ("synergy_flexion", flex),
                            ("avoidance", clip01(2.0 * (tactile - gates)))):
            self.parts[name] += self._a * (value - self.parts[name])
        peak = max(self.parts["corticospinal_peak"], self.parts["finger_corticospinal"])
        self.parts["corticospinal_peak"] = peak
        self.parts["whole_hand_synergy"] = clip01(
            2.0 * (self.parts["finger_rubrospinal"] - peak) - 1.0)
        return {"muscle_command": max(cs, rs, arm)}

    def internals(self):
        return dict(self.parts)
