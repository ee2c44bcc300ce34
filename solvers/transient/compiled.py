"""How the transient's hot path is compiled.

Numba counts a reference every time compiled code takes an array out of a named tuple or passes it on
(an atomic add, then an atomic subtract), and the kernel reaches every array through named tuples
(``structures.Kernel``, ``RunState``, ``Recorder``). In the default 5 cm run those counts took about
half of the compiled time, more than the physics (profiled with perf: two adjacent instructions of
numba's reference-count routine held 15 % of all samples). The functions of the hot path therefore run
without the runtime's reference counting (``_nrt=False``). That is safe because none of them allocates
(numba refuses to compile an allocation without the runtime), none returns an array, and every array
they touch is owned by the caller (the kernel, the run state, the recorder, the stepper's work
arrays), which holds it for the whole call. Functions marked ``inline='always'`` take the flags of the
function they are inlined into; the right-hand side, the tips' state and the events of a step are inlined
into the loops by LLVM (``HOT_INLINE``) with their own, and so are the modal blades' lateral equations, their
spin response and their tips' contacts, which numba's inlining typed again in each of the right-hand side,
the tips' state and the spin response (a cold compile of the kernels 10 % shorter, 2026-12-25).

The right-hand side's sums may be reassociated (``FAST``): a dot product written as a loop is otherwise
one chain of dependent additions, each waiting for the last (about four cycles each), which LLVM may
not split into vector lanes without leave to reorder them. Functions compiled on their own (not
inlined, e.g. ``linalg.matvec``) need the flag themselves: they do not inherit their caller's."""

from __future__ import annotations

#: numba options of a hot-path function: cached on disk, no reference counting
HOT = {"cache": True, "_nrt": False}

#: ... of one called from the loops at every step or evaluation with the kernel's named tuples: inlined by
#: LLVM into its callers (``forceinline``: compiled once, with its own flags; numba's ``inline='always'``
#: would type it again in every caller, doubling the compile time), since a call passes a named tuple by
#: value, every array's fields copied: about 1.3 us of a 6.3 us right-hand side
HOT_INLINE = {**HOT, "forceinline": True}

#: the hot path's floating-point freedom: sums may be reassociated (vectorised) and a*b + c fused;
#: NaN and infinity keep their meaning (the loop's blow-up checks)
FAST = {'reassoc', 'contract'}

#: ... of a loop over every blade at once (the blade index innermost, ``exact_shapes``, ``exact_mass``):
#: reassociated sums and numpy's division (no zero check, which would keep the loops scalar)
VECTOR = {**HOT, "fastmath": FAST, "error_model": "numpy"}
