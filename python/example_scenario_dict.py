import dvpsim
base = {
    "name": "two_mevs_notebook", "duration_s": 3.0,
    "road": {"lanes": 2, "lane_width_m": 3.5},
    "vehicles": [
        {"id": "M1", "kind": "mev", "lane": 0, "x": 0.0, "speed": 15.0},
        {"id": "M2", "kind": "mev", "lane": 1, "x": 0.0, "speed": 15.0},
        {"id": "H1", "kind": "hdv", "lane": 0, "x": 30.0, "speed": 5.0},
    ],
}
for speed in (12.0, 15.0, 18.0):
    rec = dvpsim.run(dvpsim.parse_scenario(base, set={"vehicles.M1.speed": speed}))
    print(speed, rec.outcome["score"], rec.speed[-1, rec.mevs])
frame = dvpsim.render(rec, len(rec) - 1, size=(1280, 480), camera="follow", hud=True)
