// Small Plan-stage test scenes cut from generated heaps (`generate --count 100 --seed 5000`):
// the table, the target T, the secured S and the objects within 3 cm of either's bounding
// sphere, positions rounded to 1 um. Each reproduces a securing-reach failure of the planner
// at 0866a67 (`manipulate SCENE --action lift --target T --from F --mode safe --secure S`),
// or a one-hand failure where it says so.
#pragma once

namespace supportbench::test_scenes {

// sphere09 off the table, S = cylinder03: the securing palm's straight way in swung the
// left upper arm into the table (waypoint 2/9) at every pose tried.
inline constexpr const char* kHeap5069 = R"json(
{"format":"supportbench.scene","gravity":[0.0,0.0,-9.81],"name":"heap-5069-crop","seed":5069,"version":1,"objects":[
{"friction":0.8,"id":"table","mass":0.0,"orientation_wxyz":[1.0,0.0,0.0,0.0],"position":[0.0,0.0,-0.02],"shape":{"size":[1.014242,1.014242,0.04],"type":"box"},"static":true},
{"friction":0.741965,"id":"cube00","mass":0.11943,"orientation_wxyz":[0.315678,-0.315677,-0.632727,0.632734],"position":[0.091376,0.074645,0.028864],"shape":{"size":[0.057728,0.057728,0.057728],"type":"box"},"static":false},
{"friction":0.543335,"id":"brick01","mass":0.275665,"orientation_wxyz":[1e-06,0.875717,0.482824,0.0],"position":[0.081691,-0.057269,0.019567],"shape":{"size":[0.173668,0.066951,0.039134],"type":"box"},"static":false},
{"friction":0.308158,"id":"brick02","mass":0.09305,"orientation_wxyz":[4e-06,0.999965,-0.008384,0.0],"position":[0.000505,0.105567,0.015199],"shape":{"size":[0.089532,0.062394,0.030399],"type":"box"},"static":false},
{"center_of_mass":[0.016065,0.011703,0.008847],"friction":0.421031,"id":"cylinder03","mass":0.896628,"orientation_wxyz":[0.525837,0.252974,0.660311,-0.472746],"position":[-0.066031,-0.024584,0.044911],"shape":{"height":0.172704,"radius":0.044931,"type":"cylinder"},"static":false},
{"center_of_mass":[0.017293,-0.002865,0.000813],"friction":0.574701,"id":"brick04","mass":0.206245,"orientation_wxyz":[7e-06,0.160243,0.987078,-4e-06],"position":[0.087523,-0.110791,0.063639],"shape":{"size":[0.127707,0.056134,0.049008],"type":"box"},"static":false},
{"center_of_mass":[-0.000711,0.014113,0.008936],"friction":0.623177,"id":"cube05","mass":0.132437,"orientation_wxyz":[1e-06,0.39968,0.916655,-2e-06],"position":[-0.042887,0.115812,0.059684],"shape":{"size":[0.058571,0.058571,0.058571],"type":"box"},"static":false},
{"friction":0.710292,"id":"sphere07","mass":0.16478,"orientation_wxyz":[0.889513,-0.142598,-0.35934,-0.24353],"position":[-0.118841,0.094413,0.041044],"shape":{"radius":0.041044,"type":"sphere"},"static":false},
{"friction":0.540734,"id":"cylinder08","mass":0.208912,"orientation_wxyz":[-0.487225,0.651046,-0.275934,-0.512456],"position":[-0.211461,-0.077788,0.03755],"shape":{"height":0.11886,"radius":0.03755,"type":"cylinder"},"static":false},
{"friction":0.553265,"id":"sphere09","mass":0.592372,"orientation_wxyz":[0.629085,-0.667297,0.396362,-0.043161],"position":[0.024709,0.020362,0.057045],"shape":{"radius":0.057046,"type":"sphere"},"static":false},
{"center_of_mass":[0.021779,-0.006473,0.000148],"friction":0.559203,"id":"board10","mass":0.180943,"orientation_wxyz":[0.785596,0.010861,0.040917,-0.61729],"position":[0.103192,0.072338,0.066857],"shape":{"size":[0.295154,0.061495,0.014825],"type":"box"},"static":false}
]}
)json";

// cube06 off brick02, S = cylinder18: the straight way in swung the left upper arm into
// the torso (waypoint 7/9).
inline constexpr const char* kHeap5065 = R"json(
{"format":"supportbench.scene","gravity":[0.0,0.0,-9.81],"name":"heap-5065-crop","seed":5065,"version":1,"objects":[
{"friction":0.8,"id":"table","mass":0.0,"orientation_wxyz":[1.0,0.0,0.0,0.0],"position":[0.0,0.0,-0.02],"shape":{"size":[1.138268,1.138268,0.04],"type":"box"},"static":true},
{"friction":0.785074,"id":"brick02","mass":0.104298,"orientation_wxyz":[0.912768,3.5e-05,2.4e-05,0.408478],"position":[0.029227,0.110385,0.016339],"shape":{"size":[0.190637,0.040755,0.032682],"type":"box"},"static":false},
{"center_of_mass":[0.031339,0.010733,-0.003127],"friction":0.476181,"id":"board03","mass":0.330544,"orientation_wxyz":[0.327383,-0.096399,0.039365,0.939137],"position":[-0.06499,0.112612,0.030643],"shape":{"size":[0.211512,0.105443,0.017165],"type":"box"},"static":false},
{"friction":0.575762,"id":"cube06","mass":0.679822,"orientation_wxyz":[0.696096,0.374962,-0.5995,0.124313],"position":[0.171363,0.15073,0.064466],"shape":{"size":[0.099117,0.099117,0.099117],"type":"box"},"static":false},
{"friction":0.662098,"id":"cube08","mass":0.063861,"orientation_wxyz":[-0.0,-0.359296,0.933224,0.0],"position":[0.220715,0.211471,0.027281],"shape":{"size":[0.054563,0.054563,0.054563],"type":"box"},"static":false},
{"friction":0.596719,"id":"board14","mass":0.154702,"orientation_wxyz":[0.922769,-0.377524,-0.029265,0.071533],"position":[0.062523,-0.0033,0.027095],"shape":{"size":[0.295367,0.063614,0.013461],"type":"box"},"static":false},
{"friction":0.83766,"id":"cylinder18","mass":0.667294,"orientation_wxyz":[-0.482632,0.077773,0.57292,0.65786],"position":[0.086281,0.100291,0.063637],"shape":{"height":0.161371,"radius":0.039252,"type":"cylinder"},"static":false}
]}
)json";

// brick04 off board03, S = board03: with the one pose whose straight way in was free, the
// left (securing) sensor met sphere00 on the acting hand's approach (ft_left vs sphere00);
// another pose's way in is free only in joint space.
inline constexpr const char* kHeap5096 = R"json(
{"format":"supportbench.scene","gravity":[0.0,0.0,-9.81],"name":"heap-5096-crop","seed":5096,"version":1,"objects":[
{"friction":0.8,"id":"table","mass":0.0,"orientation_wxyz":[1.0,0.0,0.0,0.0],"position":[0.0,0.0,-0.02],"shape":{"size":[0.98497,0.98497,0.04],"type":"box"},"static":true},
{"friction":0.460977,"id":"sphere00","mass":0.266241,"orientation_wxyz":[0.846317,-0.522204,-0.098065,-0.037876],"position":[-0.035993,0.098423,0.051527],"shape":{"radius":0.051527,"type":"sphere"},"static":false},
{"center_of_mass":[-0.000729,-0.002808,0.000642],"friction":0.655197,"id":"board01","mass":0.08129,"orientation_wxyz":[-4e-06,0.103805,0.994598,-8e-06],"position":[-0.024903,-0.08728,0.005629],"shape":{"size":[0.158121,0.068411,0.011259],"type":"box"},"static":false},
{"center_of_mass":[-0.024182,0.018914,0.001208],"friction":0.412117,"id":"brick02","mass":0.188546,"orientation_wxyz":[0.697206,-0.0,-0.0,-0.716871],"position":[0.088962,0.148804,0.028775],"shape":{"size":[0.117108,0.091101,0.05755],"type":"box"},"static":false},
{"friction":0.79395,"id":"board03","mass":0.058039,"orientation_wxyz":[0.152719,0.978834,-0.135161,-0.017075],"position":[0.000181,-0.061394,0.021766],"shape":{"size":[0.2714,0.085214,0.0163],"type":"box"},"static":false},
{"friction":0.423524,"id":"brick04","mass":0.342335,"orientation_wxyz":[0.987718,-0.149922,0.033495,-0.028554],"position":[0.018578,-0.013327,0.043995],"shape":{"size":[0.096705,0.094014,0.057091],"type":"box"},"static":false},
{"friction":0.769478,"id":"cylinder05","mass":0.076827,"orientation_wxyz":[-1e-06,0.620101,0.784522,0.0],"position":[0.094333,-0.011583,0.054827],"shape":{"height":0.109655,"radius":0.02541,"type":"cylinder"},"static":false},
{"center_of_mass":[0.005807,0.008305,0.012492],"friction":0.687239,"id":"cube06","mass":0.08184,"orientation_wxyz":[0.770471,-0.63715,-0.008525,-0.018479],"position":[-0.044691,-0.148094,0.036256],"shape":{"size":[0.060284,0.060284,0.060284],"type":"box"},"static":false},
{"friction":0.565128,"id":"sphere07","mass":0.03464,"orientation_wxyz":[-0.335318,0.449683,-0.027917,0.827386],"position":[0.163643,0.044763,0.030047],"shape":{"radius":0.030054,"type":"sphere"},"static":false}
]}
)json";

// brick04 off the table, one hand (`--mode naive`; objects within 10 cm of T's bounding
// sphere): from the prepose's IK, the approach of the one clear grasp (side 315 deg) runs the
// left wrist into cylinder09 (waypoint 5/6: no plan at 70f74b2); planned from a free posture
// at the contact, it clears.
inline constexpr const char* kHeap5010 = R"json(
{"format":"supportbench.scene","gravity":[0.0,0.0,-9.81],"name":"heap-5010-crop","seed":5010,"version":1,"objects":[
{"center_of_mass":[0.0,0.0,0.0],"friction":0.8,"id":"table","mass":0.0,"orientation_wxyz":[1.0,0.0,0.0,0.0],"position":[0.0,0.0,-0.02],"shape":{"size":[1.011761,1.011761,0.04],"type":"box"},"static":true},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.310224,"id":"board00","mass":0.154276,"orientation_wxyz":[0.728691,-1e-06,1e-06,-0.684843],"position":[0.015599,0.014266,0.008125],"shape":{"size":[0.210615,0.095108,0.01625],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.643264,"id":"sphere01","mass":0.055099,"orientation_wxyz":[0.793049,0.245156,-0.54819,0.102273],"position":[0.096124,-0.030779,0.025735],"shape":{"radius":0.02574,"type":"sphere"},"static":false},
{"center_of_mass":[0.012555,-0.005561,0.011416],"friction":0.811557,"id":"brick03","mass":0.424689,"orientation_wxyz":[0.74358,-0.0,1e-06,-0.668647],"position":[0.016855,0.011906,0.045214],"shape":{"size":[0.187413,0.097136,0.057928],"type":"box"},"static":false},
{"center_of_mass":[-0.012985,0.00572,0.005377],"friction":0.399231,"id":"brick04","mass":0.101888,"orientation_wxyz":[0.495245,0.495256,0.50471,0.5047],"position":[0.137645,-0.049003,0.027143],"shape":{"size":[0.108295,0.054285,0.03086],"type":"box"},"static":false},
{"center_of_mass":[-0.006807,-0.012468,0.004105],"friction":0.59144,"id":"board05","mass":0.084653,"orientation_wxyz":[0.524954,0.520883,-0.358715,-0.569586],"position":[-0.04867,0.033688,0.052962],"shape":{"size":[0.232329,0.054348,0.018173],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.464156,"id":"cube08","mass":0.526981,"orientation_wxyz":[0.0,0.684537,0.728978,0.0],"position":[0.112061,0.050348,0.045976],"shape":{"size":[0.091952,0.091952,0.091952],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.566507,"id":"cylinder09","mass":0.10353,"orientation_wxyz":[0.910099,0.099259,0.089329,-0.392285],"position":[0.080557,-0.11974,0.038276],"shape":{"height":0.0606,"radius":0.034653,"type":"cylinder"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.436065,"id":"brick11","mass":0.286856,"orientation_wxyz":[0.556556,0.011781,-0.020423,0.830476],"position":[-0.075645,-0.118068,0.047146],"shape":{"size":[0.136169,0.079701,0.050452],"type":"box"},"static":false}
]}
)json";

// board17 off cube05, S = board07 (the whole heap, positions rounded to 1 um: a crop to T's
// and S's neighbours plans from the key pose): from every key pose the planner reached at
// 410de32, the acting or securing arm met the torso, the table or a neighbour on the lines
// that follow (e.g. `ExecuteAction (approach): torso_link vs left_upper_arm`); a posture found
// at the contact, with the securing palm at its grasp, plans (SecuredFromContact).
inline constexpr const char* kHeap5017 = R"json(
{"format":"supportbench.scene","gravity":[0.0,0.0,-9.81],"name":"heap-5017","objects":[
{"center_of_mass":[0.0,0.0,0.0],"friction":0.8,"id":"table","mass":0.0,"orientation_wxyz":[1.0,0.0,0.0,0.0],"position":[0.0,0.0,-0.02],"shape":{"size":[1.061189,1.061189,0.04],"type":"box"},"static":true},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.813298,"id":"board00","mass":0.101602,"orientation_wxyz":[-0.219972,-1e-06,1.3e-05,0.975506],"position":[0.063231,-0.033395,0.0073],"shape":{"size":[0.175129,0.059759,0.014601],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.802406,"id":"brick01","mass":0.151344,"orientation_wxyz":[0.981859,1e-06,-1e-06,0.189611],"position":[0.103298,-0.106345,0.020742],"shape":{"size":[0.12775,0.097899,0.041484],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.306253,"id":"brick02","mass":0.177557,"orientation_wxyz":[0.704318,0.704318,0.062743,0.062743],"position":[0.116035,0.07099,0.032181],"shape":{"size":[0.11586,0.064361,0.052676],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.662775,"id":"sphere03","mass":0.03544,"orientation_wxyz":[0.736806,-0.310009,0.582783,-0.146202],"position":[-0.113886,0.035321,0.033256],"shape":{"radius":0.033272,"type":"sphere"},"static":false},
{"center_of_mass":[-0.020116,-0.005248,-0.004755],"friction":0.707189,"id":"brick04","mass":0.326545,"orientation_wxyz":[0.700654,-0.700654,-0.095311,0.095311],"position":[-0.054607,-0.002628,0.033777],"shape":{"size":[0.176828,0.067555,0.038256],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.708405,"id":"cube05","mass":0.265535,"orientation_wxyz":[0.495876,-0.495876,-0.50409,0.50409],"position":[0.036797,0.135448,0.044474],"shape":{"size":[0.088948,0.088948,0.088948],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.498874,"id":"cylinder06","mass":0.156453,"orientation_wxyz":[0.475999,-0.507578,-0.492316,0.52289],"position":[-0.084446,0.172735,0.031294],"shape":{"height":0.085483,"radius":0.0313,"type":"cylinder"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.604575,"id":"board07","mass":0.103554,"orientation_wxyz":[0.878963,0.026131,0.025152,-0.475509],"position":[-0.056405,-0.025052,0.075594],"shape":{"size":[0.270654,0.050874,0.016324],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.382399,"id":"board08","mass":0.03,"orientation_wxyz":[0.999799,0.012132,0.005084,-0.015152],"position":[0.117912,-0.152802,0.048242],"shape":{"size":[0.121417,0.055882,0.013496],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.792593,"id":"cube09","mass":0.07645,"orientation_wxyz":[0.017639,0.0,0.0,0.999844],"position":[-0.011036,0.065653,0.024153],"shape":{"size":[0.048305,0.048305,0.048305],"type":"box"},"static":false},
{"center_of_mass":[0.016482,0.011691,-0.009678],"friction":0.872456,"id":"brick10","mass":0.098954,"orientation_wxyz":[0.61993,-0.619933,0.340126,-0.340123],"position":[-0.097666,-0.089116,0.042795],"shape":{"size":[0.097659,0.085589,0.041169],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.879309,"id":"sphere11","mass":0.170064,"orientation_wxyz":[-0.144246,0.916812,-0.170781,0.330882],"position":[0.019561,-0.313514,0.037427],"shape":{"radius":0.037427,"type":"sphere"},"static":false},
{"center_of_mass":[0.008677,-0.008179,0.008553],"friction":0.402163,"id":"cylinder12","mass":0.062572,"orientation_wxyz":[0.339539,-0.341819,0.619133,0.620118],"position":[-0.145966,-0.148536,0.041577],"shape":{"height":0.063967,"radius":0.04159,"type":"cylinder"},"static":false},
{"center_of_mass":[0.004354,-0.007263,-0.016316],"friction":0.838853,"id":"cylinder13","mass":0.133246,"orientation_wxyz":[0.688226,0.688624,0.160636,-0.162292],"position":[-0.057829,0.081582,0.021897],"shape":{"height":0.106882,"radius":0.021897,"type":"cylinder"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.49683,"id":"cylinder14","mass":0.082133,"orientation_wxyz":[-0.425128,0.693946,-0.135788,0.565036],"position":[-0.234761,-0.08088,0.024608],"shape":{"height":0.095031,"radius":0.024608,"type":"cylinder"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.814662,"id":"brick15","mass":0.213656,"orientation_wxyz":[-0.072763,0.901073,-0.166554,-0.393741],"position":[0.043603,5.8e-05,0.085407],"shape":{"size":[0.159333,0.061274,0.036348],"type":"box"},"static":false},
{"center_of_mass":[0.014964,-0.001907,0.007541],"friction":0.759392,"id":"brick16","mass":0.144708,"orientation_wxyz":[-0.052151,-0.136592,0.848574,0.508474],"position":[0.099154,-0.057278,0.097775],"shape":{"size":[0.122292,0.096962,0.065264],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.322247,"id":"board17","mass":0.244212,"orientation_wxyz":[0.004291,-0.587669,0.809067,0.006116],"position":[-0.035887,0.005362,0.094325],"shape":{"size":[0.295296,0.07361,0.013275],"type":"box"},"static":false}],"seed":5017,"version":1}
)json";

// brick07 off board00, S = cylinder05 (the whole heap, positions rounded to 1 um), a thin
// cylinder (r 2 cm) leaning on T: at 410de32 the securing pose the plan took, beside S off
// centre, closed on air 4 cm from S (the grip let go at once) and S fell as T rose.
inline constexpr const char* kHeap5083 = R"json(
{"format":"supportbench.scene","gravity":[0.0,0.0,-9.81],"name":"heap-5083","objects":[
{"center_of_mass":[0.0,0.0,0.0],"friction":0.8,"id":"table","mass":0.0,"orientation_wxyz":[1.0,0.0,0.0,0.0],"position":[0.0,0.0,-0.02],"shape":{"size":[1.012553,1.012553,0.04],"type":"box"},"static":true},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.42726,"id":"board00","mass":0.116065,"orientation_wxyz":[0.960273,6e-06,-2e-06,0.279061],"position":[-0.008136,-0.047137,0.007766],"shape":{"size":[0.168933,0.090051,0.015535],"type":"box"},"static":false},
{"center_of_mass":[-0.008841,-0.007047,0.000528],"friction":0.848515,"id":"cylinder01","mass":0.170246,"orientation_wxyz":[0.033874,0.706756,0.021828,0.706309],"position":[0.047787,-0.165667,0.022287],"shape":{"height":0.149415,"radius":0.022292,"type":"cylinder"},"static":false},
{"center_of_mass":[-0.016945,0.018569,0.006819],"friction":0.54527,"id":"brick02","mass":0.073984,"orientation_wxyz":[0.0,0.705545,0.708665,0.0],"position":[0.144656,0.05189,0.019751],"shape":{"size":[0.134315,0.076961,0.039502],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.825179,"id":"brick03","mass":0.137336,"orientation_wxyz":[-0.014579,-0.704993,0.706027,-0.065566],"position":[-0.109894,-0.005478,0.036143],"shape":{"size":[0.120127,0.088372,0.052819],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.605216,"id":"board04","mass":0.042494,"orientation_wxyz":[-0.025072,-0.078054,0.977001,0.196843],"position":[0.086163,-0.067273,0.024519],"shape":{"size":[0.135213,0.083186,0.015466],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.587399,"id":"cylinder05","mass":0.164812,"orientation_wxyz":[0.081993,0.572528,-0.175462,0.796682],"position":[0.050679,0.080247,0.04303],"shape":{"height":0.166847,"radius":0.020421,"type":"cylinder"},"static":false},
{"center_of_mass":[0.00109,-0.004801,-0.013508],"friction":0.447369,"id":"cylinder06","mass":0.139614,"orientation_wxyz":[0.544581,0.4514,0.544277,0.451034],"position":[-0.084052,0.152846,0.025221],"shape":{"height":0.129722,"radius":0.025222,"type":"cylinder"},"static":false},
{"center_of_mass":[0.019386,-0.006992,0.006521],"friction":0.879484,"id":"brick07","mass":0.436763,"orientation_wxyz":[0.733356,0.141264,0.618886,-0.243336],"position":[-0.022885,0.0492,0.090439],"shape":{"size":[0.165344,0.080665,0.061012],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.865851,"id":"brick08","mass":0.085444,"orientation_wxyz":[0.002745,-0.002744,-0.7071,0.707103],"position":[-0.095023,0.08096,0.02473],"shape":{"size":[0.097273,0.04946,0.048981],"type":"box"},"static":false},
{"center_of_mass":[-0.014364,-0.01014,0.005248],"friction":0.697246,"id":"cube09","mass":0.124887,"orientation_wxyz":[0.349585,0.621742,0.396486,0.57795],"position":[0.038913,-0.120545,0.047134],"shape":{"size":[0.057917,0.057917,0.057917],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.509415,"id":"cylinder10","mass":0.104933,"orientation_wxyz":[0.150079,0.136467,0.693811,-0.690999],"position":[-0.31573,0.024309,0.030199],"shape":{"height":0.121937,"radius":0.030199,"type":"cylinder"},"static":false},
{"center_of_mass":[0.013741,0.001229,0.000791],"friction":0.322438,"id":"board11","mass":0.150835,"orientation_wxyz":[0.016734,0.093883,-0.183725,0.978341],"position":[0.043084,-0.057245,0.060528],"shape":{"size":[0.238726,0.06325,0.014463],"type":"box"},"static":false},
{"center_of_mass":[0.0,0.0,0.0],"friction":0.88699,"id":"brick12","mass":0.322743,"orientation_wxyz":[0.748117,-0.654698,-0.085554,-0.066118],"position":[-0.082572,-0.121088,0.047003],"shape":{"size":[0.083315,0.069945,0.065578],"type":"box"},"static":false}],"seed":5083,"version":1}
)json";

}  // namespace supportbench::test_scenes
