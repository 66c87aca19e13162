CONNECTING SYSTEM dsc_loops " the same square demand to both loops
w[c] = y[sq]
y[c] = y[dsc_plant_a]
u[dsc_plant_a] = u[c]
w[dsc_ref] = y[sq]
y[dsc_ref] = y[dsc_plant_b]
u[dsc_plant_b] = u[dsc_ref]
END
