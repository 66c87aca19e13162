" A system that does not load: 'dx' is assigned from a name nothing defines.
CONTINUOUS SYSTEM typo
STATE x
DER dx
dx = -kk*x
k: 2
x: 1
END
