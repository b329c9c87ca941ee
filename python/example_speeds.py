import matplotlib; matplotlib.use("Agg"); import matplotlib.pyplot as plt
import dvpsim
rec = dvpsim.run(dvpsim.load_scenario("scenarios/fig4_five_mevs.toml"))
for i in rec.mevs: plt.plot(rec.t, rec.speed[:, i], label=rec.ids[i])
plt.xlabel("t (s)"); plt.ylabel("speed (m/s)"); plt.legend(); plt.savefig("mev_speeds.png")
