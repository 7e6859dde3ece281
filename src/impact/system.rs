//! The equations of motion of one impact as an ODE system, its discrete state (phase,
//! history, stick/slip) and its event functions.
//!
//! State layout: `[s, v_n]` for normal impacts of laws without internal variable
//! (D = 2), `[s, v_n, z]` with one (D = 3), and
//! `[s, v_n, z, τ, u, ω]` for oblique ones (D = 6): overlap, its rate, the law's
//! internal variable, the tangential spring force, the tangential velocity of the
//! centre and the angular velocity (contact-point velocity v_c = u + Rω).

use super::scene::ImpactScene;
use crate::contact::tangential::SlipState;
use crate::contact::{History, Kinematics, NormalLaw};
use crate::math::Real;
use crate::numerics::ode::{EventSystem, OdeSystem, Vector};

/// Where an approach to the analytic end aims, as a fraction of its threshold gap: just
/// past the threshold, as far from the contact point (and its singularity) as possible.
pub(crate) const LANDING_GAP: Real = 0.8;

pub(crate) const S: usize = 0;
pub(crate) const V: usize = 1;
pub(crate) const Z: usize = 2;
pub(crate) const TAU: usize = 3;
pub(crate) const U: usize = 4;
pub(crate) const W: usize = 5;

/// The law's internal variable (0 for states without one).
#[inline]
pub(crate) fn internal<const D: usize>(y: &Vector<D>) -> Real {
    if D > Z { y[Z] } else { 0.0 }
}

/// Phase of the contact.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Phase {
    /// Free flight towards the target.
    Approach,
    /// Loading: the loading curve is used unconditionally, so the right-hand side stays
    /// smooth up to and slightly beyond the maximum (where the event restarts the step).
    Loading,
    /// After the maximum overlap: the unloading curve of the recorded history.
    Unloading,
}

/// An event: a function that is positive before and crosses zero at the event.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Event {
    ContactStart,
    MaxOverlap,
    Separation,
    /// The gap to separation fell to `end_gap` (the analytic end takes over).
    NearSeparation,
    StickToSlip,
    SlipToStick,
}

pub(crate) struct ImpactSystem<'a, const D: usize> {
    pub scene: &'a ImpactScene,
    pub phase: Phase,
    /// History used by the force in the current phase.
    pub history: History,
    pub slip: SlipState,
    /// Time step of the directional finite differences of the event functions, s.
    pub fd_time: Real,
    /// Gap at which the analytic end takes over (0: integrate to separation).
    pub end_gap: Real,
    /// Overlap at which the contact starts (the permanent overlap of an earlier load), m.
    pub contact_overlap: Real,
    /// Hold the stuck spring's force to Coulomb's limit at every evaluation (fixed-step
    /// methods: the stages of a step that passes the end of a stick stay within the limit,
    /// and as their weights are positive, so does the step's tangential impulse).
    pub clip_stick: bool,
    inertia: Real,
    inverse_mass: Real,
    normal_gravity: Real,
}

impl<'a, const D: usize> ImpactSystem<'a, D> {
    pub fn new(scene: &'a ImpactScene, phase: Phase, fd_time: Real) -> Self {
        ImpactSystem {
            scene,
            phase,
            history: History::default(),
            slip: SlipState::Stick,
            fd_time,
            end_gap: 0.0,
            contact_overlap: 0.0,
            clip_stick: false,
            inertia: scene.inertia(),
            inverse_mass: 1.0 / scene.mass,
            normal_gravity: scene.normal_gravity,
        }
    }

    #[inline]
    pub fn kinematics(y: &Vector<D>) -> Kinematics {
        Kinematics {
            overlap: y[S],
            rate: y[V],
            internal: internal(y),
        }
    }

    /// Normal force, N.
    #[inline]
    pub fn normal_force(&self, y: &Vector<D>) -> Real {
        if self.phase == Phase::Approach || y[S] <= 0.0 {
            0.0
        } else {
            self.scene.law.force(&Self::kinematics(y), &self.history)
        }
    }

    /// The normal force the equations of motion use: the law's formula continued past
    /// the ends of the contact where it continues smoothly (see `rhs`), N.
    #[inline]
    pub fn contact_force(&self, y: &Vector<D>) -> Real {
        if self.phase != Phase::Approach && self.scene.law.continues_past_separation() {
            self.scene.law.raw_force(&Self::kinematics(y), &self.history)
        } else {
            self.normal_force(y)
        }
    }

    /// Coulomb's limit μ·max(F_n, 0) of the tangential force, N: F_n is the whole force
    /// the law produces at that instant (its damping included), and a contact that pulls
    /// or carries no force carries no friction.
    #[inline]
    pub fn friction_limit(&self, fn_: Real) -> Real {
        self.friction() * fn_.max(0.0)
    }

    /// Tangential stiffness κ·k_n(s) of the current branch, N/m.
    fn tangential_stiffness(&self, s: Real) -> Real {
        let kappa = self.scene.tangential.map_or(0.0, |t| t.stiffness_ratio);
        kappa * self.scene.law.stiffness(&Kinematics::at(s), &self.history).max(0.0)
    }

    fn friction(&self) -> Real {
        self.scene.tangential.map_or(0.0, |t| t.friction)
    }

    /// Rate of the spring force in stick: k_t v_c, plus the proportional reduction when
    /// k_t decreases (no energy is created).
    fn stick_force_rate(&self, y: &Vector<D>, tau: Real) -> Real {
        let s = y[S];
        let kt = self.tangential_stiffness(s);
        if kt <= 0.0 {
            return 0.0;
        }
        let vc = y[U] + self.scene.radius * y[W];
        let ds = 1e-7 * s.abs().max(1e-15);
        let dkt = (self.tangential_stiffness(s + ds) - self.tangential_stiffness((s - ds).max(0.0)))
            / (s + ds - (s - ds).max(0.0));
        let kt_rate = dkt * y[V];
        kt * vc + kt_rate.min(0.0) / kt * tau
    }

    /// Tangential force on the granule, N.
    #[inline]
    pub fn tangential_force(&self, y: &Vector<D>, fn_: Real) -> Real {
        match self.slip {
            SlipState::Stick if self.clip_stick => {
                let cap = self.friction_limit(fn_);
                (-y[TAU]).clamp(-cap, cap)
            }
            SlipState::Stick => -y[TAU],
            SlipState::Slip(sigma) => -sigma * self.friction_limit(fn_),
        }
    }

    /// dF_n/dt along the trajectory by a central difference, N/s.
    pub fn normal_force_rate(&self, y: &Vector<D>) -> Real {
        let d = self.rhs(0.0, y);
        let dt = self.fd_time;
        let mut yp = *y;
        let mut ym = *y;
        for i in [S, V, Z] {
            if i < D {
                yp[i] += dt * d[i];
                ym[i] -= dt * d[i];
            }
        }
        (self.normal_force(&yp) - self.normal_force(&ym)) / (2.0 * dt)
    }

    /// The events that can end the current step.
    pub fn active_events(&self) -> ([Event; 2], usize) {
        let first = match self.phase {
            Phase::Approach => Event::ContactStart,
            Phase::Loading => Event::MaxOverlap,
            Phase::Unloading if self.end_gap > 0.0 => Event::NearSeparation,
            Phase::Unloading => Event::Separation,
        };
        if D == 6 && self.phase != Phase::Approach && self.scene.tangential.is_some() {
            let second = match self.slip {
                SlipState::Stick => Event::StickToSlip,
                SlipState::Slip(_) => Event::SlipToStick,
            };
            ([first, second], 2)
        } else {
            ([first, first], 1)
        }
    }

    /// Value of an event function (positive before the event).
    pub fn event_value(&self, event: Event, y: &Vector<D>) -> Real {
        match event {
            Event::ContactStart => self.contact_overlap - y[S],
            Event::MaxOverlap => y[V],
            Event::Separation => self.scene.law.separation_gap(&Self::kinematics(y), &self.history),
            Event::NearSeparation => self.scene.law.separation_gap(&Self::kinematics(y), &self.history) - self.end_gap,
            Event::StickToSlip => {
                // μF_n, not Coulomb's limit μ·max(F_n, 0): the same zero crossing, but in
                // tension the function stays negative instead of touching zero where the
                // spring passes through zero, a zero the root finder took for the event
                // when one DOP853 step spanned both (the contact stuck on into tension).
                let margin = self.friction() * self.contact_force(y) - y[TAU].abs();
                // Exactly at the limit the stick phase has just begun: at contact start
                // (both zero) or from slip, where the spring is set to the limit. Positive,
                // so that the first step that takes the spring beyond the limit is an
                // event (a zero start is no crossing: a step that went from there past the
                // end of the stick, as DOP853's long steps did, stuck on into tension).
                if margin == 0.0 { Real::MIN_POSITIVE } else { margin }
            }
            Event::SlipToStick => {
                let SlipState::Slip(sigma) = self.slip else { return 1.0 };
                let fn_ = self.contact_force(y);
                if fn_ <= 0.0 {
                    return 1.0;
                }
                let tau = sigma * self.friction_limit(fn_);
                sigma * self.stick_force_rate(y, tau) - self.friction() * self.normal_force_rate(y)
            }
        }
    }

    /// Stick or slip at contact start: the spring force a stick phase would build up to
    /// a small overlap s_ε, |v_c|/v_n ∫₀^{s_ε} k_t ds, against the Coulomb limit μF_n(s_ε).
    pub fn initial_slip_state(&self, y: &Vector<D>) -> SlipState {
        let vc = y[U] + self.scene.radius * y[W];
        if vc == 0.0 {
            return SlipState::Stick;
        }
        let se = 1e-9 * self.scene.rough_max_overlap();
        let mut probe = *y;
        probe[S] = se;
        let spring = se / 6.0
            * (self.tangential_stiffness(0.0)
                + 4.0 * self.tangential_stiffness(0.5 * se)
                + self.tangential_stiffness(se));
        let built = vc.abs() / y[V].max(1e-300) * spring;
        if built <= self.friction() * self.normal_force(&probe) {
            SlipState::Stick
        } else {
            SlipState::Slip(vc.signum())
        }
    }
}

impl<const D: usize> EventSystem<D> for ImpactSystem<'_, D> {
    type Event = Event;
    fn active_events(&self) -> ([Event; 2], usize) {
        ImpactSystem::active_events(self)
    }
    fn event_value(&self, event: Event, y: &Vector<D>) -> Real {
        ImpactSystem::event_value(self, event, y)
    }
    /// A stick or slip phase may begin and end within one step (a brief slip while the
    /// spring passes near Coulomb's limit): their functions are sampled inside each step.
    /// (A brief stick missed inside a slip step carries friction at the limit instead of
    /// below it, never beyond: slip-to-stick is located at step ends only.)
    fn may_dip(&self, event: Event) -> bool {
        event == Event::StickToSlip
    }
    /// Past the analytic-end threshold a retry aims between the threshold and separation
    /// (where the force is still smooth); elsewhere just past the event.
    fn retry_target(&self, event: Event, g0: Real) -> Real {
        if event == Event::NearSeparation {
            (LANDING_GAP - 1.0) * self.end_gap
        } else {
            -1e-3 * g0
        }
    }
}

impl<const D: usize> OdeSystem<D> for ImpactSystem<'_, D> {
    #[inline]
    fn rhs(&self, _t: Real, y: &Vector<D>) -> Vector<D> {
        // In contact, a law whose formula continues smoothly past the ends of the contact
        // is integrated with it, so that the steps at contact start and across the end stay
        // smooth and the separation event is found on the dense output (no kink to reject
        // steps on).
        let fn_ = self.contact_force(y);
        let mut d = Vector::<D>::zeros();
        d[S] = y[V];
        d[V] = self.normal_gravity - fn_ * self.inverse_mass;
        if D > Z && self.phase != Phase::Approach && self.scene.law.has_internal_variable() {
            d[Z] = self.scene.law.internal_rate(&Self::kinematics(y), &self.history);
        }
        if D == 6 {
            let ft = self.tangential_force(y, fn_);
            if self.slip == SlipState::Stick && self.phase != Phase::Approach {
                d[TAU] = self.stick_force_rate(y, y[TAU]);
            }
            d[U] = ft * self.inverse_mass;
            d[W] = self.scene.radius * ft / self.inertia;
        }
        d
    }
    fn second_order_pairs(&self) -> &[(usize, usize)] {
        &[(S, V)]
    }
    fn free_velocities(&self) -> &[usize] {
        if D == 6 { &[U, W] } else { &[] }
    }
}
