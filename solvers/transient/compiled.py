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
function they are inlined into.

The right-hand side's sums may be reassociated (``FAST``): a dot product written as a loop is otherwise
one chain of dependent additions, each waiting for the last (about four cycles each), which LLVM may
not split into vector lanes without leave to reorder them. Functions compiled on their own (not
inlined, e.g. ``linalg.matvec``) need the flag themselves: they do not inherit their caller's."""

from __future__ import annotations

#: numba options of a hot-path function: cached on disk, no reference counting
HOT = {"cache": True, "_nrt": False}

#: the hot path's floating-point freedom: sums may be reassociated (vectorised) and a*b + c fused;
#: NaN and infinity keep their meaning (the loop's blow-up checks)
FAST = {'reassoc', 'contract'}
