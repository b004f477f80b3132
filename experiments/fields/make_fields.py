# Writes experiments/fields/field01.json ... field15.json (run: python3 make_fields.py experiments/fields).
# The situations lists were checked with field-report (tests/eval) on the SFCR table.
import json, math, sys
PI = math.pi
def box(x0, y0, x1, y1): return [[x0,y0],[x1,y0],[x1,y1],[x0,y1]]
F = {}
F['field01'] = dict(description="free space: nothing between the start and a target across the office",
  walls=[], obstacles=[], start=[1.5,1.5,0.0], targets=[[7.5,7.0]], time_limit_s=60, situations=[0])
F['field02'] = dict(description="goal against rwall (the paper's field 2): a long wall on the right, the target ahead and away from it",
  walls=[[2.6,0.0,2.6,8.0]], obstacles=[], start=[2.0,1.0,PI/2], targets=[[1.8,8.5]], time_limit_s=60, situations=[0,1,4,5])
F['field03'] = dict(description="goal against lwall: field02 mirrored, a long wall on the left, the target ahead and away from it",
  walls=[[7.4,0.0,7.4,8.0]], obstacles=[], start=[8.0,1.0,PI/2], targets=[[8.2,8.5]], time_limit_s=60, situations=[0,2,4,6])
F['field04'] = dict(description="corridor 1.5 m wide and 5 m long, target straight beyond its end",
  walls=[[2.0,4.25,7.0,4.25],[2.0,5.75,7.0,5.75]], obstacles=[], start=[1.0,5.0,0.0], targets=[[9.0,5.0]], time_limit_s=60, situations=[0,3,4,7])
F['field05'] = dict(description="narrow corridor 1.0 m wide, the only way through a wall across the office",
  walls=[[3.0,4.5,7.0,4.5],[3.0,5.5,7.0,5.5],[3.0,0.0,3.0,4.5],[3.0,5.5,3.0,10.0]], obstacles=[], start=[1.0,4.8,0.0], targets=[[9.0,5.0]], time_limit_s=60, situations=[0,3,4,5,7])
F['field06'] = dict(description="the paper's field 6: a 1.5 m corridor from the start, the target past its end, a line obstacle behind the target",
  walls=[[1.75,0.0,1.75,3.5],[3.25,0.0,3.25,3.5],[2.0,5.5,4.0,5.5]], obstacles=[], start=[2.5,1.25,PI/2], targets=[[3.0,4.75]], time_limit_s=30, situations=[0,2,3,4,6,7])
F['field07'] = dict(description="a 3 m box across the way between the start and the target",
  walls=[], obstacles=[box(3.5,4.5,6.5,5.5)], start=[5.0,1.0,PI/2], targets=[[5.0,9.0]], time_limit_s=60, situations=[0,1,4,5])
F['field08'] = dict(description="corner: along a wall on the left into an inner corner, then along the other wall to the target",
  walls=[[2.0,2.0,2.0,8.0],[2.0,8.0,8.0,8.0]], obstacles=[], start=[2.6,2.5,PI/2], targets=[[8.0,7.2]], time_limit_s=60, situations=[0,2,4,6])
F['field09'] = dict(description="narrow passage: a 1.0 m doorway between two door posts in a wall across the office",
  walls=[[0.0,5.0,4.0,5.0],[6.0,5.0,10.0,5.0]], obstacles=[box(4.0,4.75,4.5,5.25), box(5.5,4.75,6.0,5.25)], start=[5.0,1.0,PI/2], targets=[[5.0,9.0]], time_limit_s=60, situations=[0,3,4,5,7])
F['field10'] = dict(description="U-shaped dead end (trap) opening toward the start, the target behind it",
  walls=[[3.5,3.5,3.5,6.0],[3.5,6.0,6.5,6.0],[6.5,6.0,6.5,3.5]], obstacles=[], start=[5.0,1.5,PI/2], targets=[[5.0,8.5]], time_limit_s=90, situations=[0,4,5,6,7])
F['field11'] = dict(description="several targets: three in turn, a pillar on the second leg",
  walls=[], obstacles=[box(7.5,4.5,8.5,5.5)], start=[2.0,2.0,0.0], targets=[[8.0,2.0],[8.0,8.0],[2.0,8.0]], time_limit_s=40, situations=[0,4,7])
F['field12'] = dict(description="short pillars passed close on the right",
  walls=[], obstacles=[box(3.0,4.1,3.3,4.4), box(6.0,4.1,6.3,4.4)], start=[1.0,5.0,0.0], targets=[[9.0,5.0]], time_limit_s=60, situations=[0,1,4])
F['field13'] = dict(description="short pillars passed close on the left",
  walls=[], obstacles=[box(3.0,5.6,3.3,5.9), box(6.0,5.6,6.3,5.9)], start=[1.0,5.0,0.0], targets=[[9.0,5.0]], time_limit_s=60, situations=[0,2,4])
F['field14'] = dict(description="a 1.5 m corridor with a right-angle bend",
  walls=[[0.0,1.0,6.0,1.0],[0.0,2.5,4.5,2.5],[6.0,1.0,6.0,8.0],[4.5,2.5,4.5,8.0]], obstacles=[], start=[1.0,1.75,0.0], targets=[[5.25,9.0]], time_limit_s=60, situations=[3,4,6,7])
F['field15'] = dict(description="office: two rooms joined by a door, a desk in the way, two targets",
  walls=[[0.0,5.0,4.25,5.0],[5.75,5.0,10.0,5.0]], obstacles=[box(6.5,2.0,8.0,3.0)], start=[8.0,1.0,PI/2], targets=[[5.0,8.0],[1.5,8.5]], time_limit_s=60, situations=[0,1,2,4,6])
out = sys.argv[1]
for name, f in F.items():
  d = {"format": "psfc-field", "version": 1, "name": name, "description": f['description'], "size": [10.0, 10.0]}
  d.update({k: f[k] for k in ['walls','obstacles','start','targets','time_limit_s','situations']})
  txt = json.dumps(d, indent=2)
  open(f"{out}/{name}.json", "w").write(txt + "\n")
