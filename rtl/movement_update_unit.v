// Movement update unit (paper section 4.3.4, Fig. 6; the model: hw::move_particle in
// sc_models/datapath/units.hpp): three pipelines, (x, vx), (y, vy) and (theta, w), with
// Cundall's local damping f - alpha |f| sign(v), gravity, the position increment re-quantised
// from the velocity format (MOVE_MODE, fpga.movement_rounding), the angle in binary degrees
// (omega_to_angle, wrapping at the word) and the reflecting walls (reflect = 1 when
// physics.walls = reflect; x_base, width, half_height as the control unit's registers).
//
// One particle per clock. Latency 5 clocks (input sampled at edge 1, outputs registered at
// edge 5), initiation interval 1. Stage 1: fy - gravity and |f|. Stage 2: the three damping
// KCMs (alpha) and the damped forces. Stage 3: the new velocities. Stage 4: the positions and
// the angle (the omega-to-angle KCM). Stage 5: the walls.
// sat_v, sat_w, sat_pos: the saturations of this particle, counted as hw::Sat::mu_v,
// mu_omega and mu_pos count them.
//
// W: the word; PF, VF: position and velocity fraction bits; XW: the boundary registers and the
// x, y results (x relative to x_base after a reflection may leave the word; the model keeps it).
`include "dp_lib.v"
module movement_update_unit #(
  parameter W = 16, parameter PF = 10, parameter VF = 18, parameter XW = 32,
  parameter PROD_MODE = `DP_RND_INF, parameter MOVE_MODE = `DP_TRN_ZERO,
  parameter ALPHA_RAW = 0, parameter ALPHA_F = 0,
  parameter O2A_RAW = 0, parameter O2A_F = 0,
  parameter GRAVITY = 0
) (
  input  wire clk,
  input  wire in_valid,
  input  wire signed [W-1:0] x, y, theta, vx, vy, w,
  input  wire signed [W-1:0] fx, fy, m,
  input  wire signed [XW-1:0] x_base, width, half_height,
  input  wire reflect,
  output reg  out_valid,
  output reg  signed [XW-1:0] x_o, y_o,
  output reg  signed [W-1:0] theta_o, vx_o, vy_o, w_o,
  output reg  [2:0] sat_v,
  output reg  [1:0] sat_w,
  output reg  [1:0] sat_pos
);
  localparam RAWW = W + 1;  // a KCM constant: at most 2^(W-1) - 1 (fx::Kcm::make), unsigned here
  localparam signed [W:0] G = GRAVITY;
  localparam signed [XW+3:0] R = 1 <<< (PF - 1);

  // Stage 1: fy - gravity, saturated (mu_v); |f| for the damping.
  wire signed [W:0] fyg_wide = $signed(fy) - G;
  wire signed [W-1:0] fyg;
  wire s_fyg;
  dp_sat #(.IW(W + 1), .OW(W)) u_fyg (.v(fyg_wide), .q(fyg), .sat(s_fyg));
  reg v_s1 = 1'b0;
  reg signed [W-1:0] x_s1, y_s1, th_s1, vx_s1, vy_s1, w_s1, fx_s1, fy_s1, m_s1;
  reg sfyg_s1;
  reg signed [XW-1:0] xb_s1, wd_s1, hh_s1;
  reg rf_s1;
  always @(posedge clk) begin
    v_s1 <= in_valid;
    {x_s1, y_s1, th_s1, vx_s1, vy_s1, w_s1} <= {x, y, theta, vx, vy, w};
    fx_s1 <= fx;
    fy_s1 <= fyg;
    m_s1 <= m;
    sfyg_s1 <= s_fyg;
    {xb_s1, wd_s1, hh_s1, rf_s1} <= {x_base, width, half_height, reflect};
  end

  // Stage 2: detail::damp for fx (sign of vx), fy - g (vy), m (w): f when v = 0 or f = 0 or
  // alpha = 0; else f -+ alpha |f|, each step saturated.
  wire signed [W-1:0] fxd, fyd, md;
  wire sx_a, sx_s, sy_a, sy_s, sm_a, sm_s;
  mu_damp #(.W(W), .VF(VF), .RAWW(RAWW), .RAW(ALPHA_RAW), .KF(ALPHA_F), .MODE(PROD_MODE))
    u_dx (.f(fx_s1), .v(vx_s1), .q(fxd), .sat_kcm(sx_a), .sat_sum(sx_s)),
    u_dy (.f(fy_s1), .v(vy_s1), .q(fyd), .sat_kcm(sy_a), .sat_sum(sy_s)),
    u_dm (.f(m_s1), .v(w_s1), .q(md), .sat_kcm(sm_a), .sat_sum(sm_s));
  reg v_s2 = 1'b0;
  reg signed [W-1:0] x_s2, y_s2, th_s2, vx_s2, vy_s2, w_s2, fxd_s2, fyd_s2, md_s2;
  reg [2:0] sv_s2;
  reg [1:0] sw_s2;
  reg signed [XW-1:0] xb_s2, wd_s2, hh_s2;
  reg rf_s2;
  always @(posedge clk) begin
    v_s2 <= v_s1;
    {x_s2, y_s2, th_s2, vx_s2, vy_s2, w_s2} <= {x_s1, y_s1, th_s1, vx_s1, vy_s1, w_s1};
    {fxd_s2, fyd_s2, md_s2} <= {fxd, fyd, md};
    sv_s2 <= {2'b00, sfyg_s1} + {2'b00, sx_a} + {2'b00, sx_s} + {2'b00, sy_a} + {2'b00, sy_s};
    sw_s2 <= {1'b0, sm_a} + {1'b0, sm_s};
    {xb_s2, wd_s2, hh_s2, rf_s2} <= {xb_s1, wd_s1, hh_s1, rf_s1};
  end

  // Stage 3: v + damped force (mu_v), w + 4 M (mu_omega).
  wire signed [W-1:0] vxn, vyn, wn;
  wire s_vx, s_vy, s_w;
  dp_sat #(.IW(W + 1), .OW(W)) u_vx (.v($signed(vx_s2) + $signed(fxd_s2)), .q(vxn), .sat(s_vx));
  dp_sat #(.IW(W + 1), .OW(W)) u_vy (.v($signed(vy_s2) + $signed(fyd_s2)), .q(vyn), .sat(s_vy));
  dp_sat #(.IW(W + 3), .OW(W)) u_w (.v($signed(w_s2) + ($signed(md_s2) <<< 2)), .q(wn), .sat(s_w));
  reg v_s3 = 1'b0;
  reg signed [W-1:0] x_s3, y_s3, th_s3, vx_s3, vy_s3, w_s3;
  reg [2:0] sv_s3;
  reg [1:0] sw_s3;
  reg signed [XW-1:0] xb_s3, wd_s3, hh_s3;
  reg rf_s3;
  always @(posedge clk) begin
    v_s3 <= v_s2;
    {x_s3, y_s3, th_s3} <= {x_s2, y_s2, th_s2};
    {vx_s3, vy_s3, w_s3} <= {vxn, vyn, wn};
    sv_s3 <= sv_s2 + {2'b00, s_vx} + {2'b00, s_vy};
    sw_s3 <= sw_s2 + {1'b0, s_w};
    {xb_s3, wd_s3, hh_s3, rf_s3} <= {xb_s2, wd_s2, hh_s2, rf_s2};
  end

  // Stage 4: x + v re-quantised to the position format (mu_pos); theta + w omega_to_angle,
  // wrapped at the word.
  localparam SH = VF - PF;
  localparam DW = (SH > 0) ? W + 1 - SH : W - SH;  // the position increment
  wire signed [DW-1:0] dxp, dyp;
  dp_requant #(.IW(W), .SHIFT(SH), .MODE(MOVE_MODE), .OW(DW)) u_dxp (.v(vx_s3), .q(dxp));
  dp_requant #(.IW(W), .SHIFT(SH), .MODE(MOVE_MODE), .OW(DW)) u_dyp (.v(vy_s3), .q(dyp));
  localparam SW = (DW > W ? DW : W) + 1;
  wire signed [W-1:0] xn, yn;
  wire s_x, s_y;
  dp_sat #(.IW(SW), .OW(W)) u_x (.v($signed(x_s3) + $signed(dxp)), .q(xn), .sat(s_x));
  dp_sat #(.IW(SW), .OW(W)) u_y (.v($signed(y_s3) + $signed(dyp)), .q(yn), .sat(s_y));
  localparam signed [RAWW-1:0] O2A_K = O2A_RAW;
  wire signed [W+RAWW-1:0] wp = $signed(w_s3) * O2A_K;
  localparam TW = (O2A_F > 0) ? W + RAWW + 1 - O2A_F : W + RAWW - O2A_F;
  wire signed [TW-1:0] dth;
  dp_requant #(.IW(W + RAWW), .SHIFT(O2A_F), .MODE(PROD_MODE), .OW(TW)) u_dth (.v(wp), .q(dth));
  /* verilator lint_off UNUSEDSIGNAL */
  localparam THW = (TW > W ? TW : W) + 1;
  wire signed [THW-1:0] thn = $signed(th_s3) + $signed(dth);  // only the low W bits stay (fx::wrap)
  /* verilator lint_on UNUSEDSIGNAL */
  reg v_s4 = 1'b0;
  reg signed [W-1:0] x_s4, y_s4, th_s4, vx_s4, vy_s4, w_s4;
  reg [2:0] sv_s4;
  reg [1:0] sw_s4, sp_s4;
  reg signed [XW-1:0] xb_s4, wd_s4, hh_s4;
  reg rf_s4;
  always @(posedge clk) begin
    v_s4 <= v_s3;
    {x_s4, y_s4, th_s4} <= {xn, yn, thn[W-1:0]};
    {vx_s4, vy_s4, w_s4} <= {vx_s3, vy_s3, w_s3};
    sv_s4 <= sv_s3;
    sw_s4 <= sw_s3;
    sp_s4 <= {1'b0, s_x} + {1'b0, s_y};
    {xb_s4, wd_s4, hh_s4, rf_s4} <= {xb_s3, wd_s3, hh_s3, rf_s3};
  end

  // Stage 5: the reflecting walls (detail::reflect_low, reflect_high): the centre mirrored
  // back inside [R, width - R] (x in the domain, x_base + x) and [R - h/2, h/2 - R], the
  // velocity turned inwards.
  localparam EW = XW + 4;
  wire signed [EW-1:0] xg0 = $signed(xb_s4) + $signed(x_s4);
  wire signed [EW-1:0] x_hi = $signed(wd_s4) - R;
  wire signed [EW-1:0] y_lo = R - $signed(hh_s4);
  wire signed [EW-1:0] y_hi = $signed(hh_s4) - R;
  wire lo_x = xg0 < R;
  wire signed [EW-1:0] xg1 = lo_x ? (R <<< 1) - xg0 : xg0;
  wire signed [W-1:0] vx_l = (lo_x && vx_s4[W-1]) ? -vx_s4 : vx_s4;
  wire hi_x = xg1 > x_hi;
  wire signed [EW-1:0] xg2 = hi_x ? (x_hi <<< 1) - xg1 : xg1;
  wire signed [W-1:0] vx_h = (hi_x && !vx_l[W-1] && vx_l != 0) ? -vx_l : vx_l;
  wire signed [EW-1:0] y0 = $signed(y_s4);
  wire lo_y = y0 < y_lo;
  wire signed [EW-1:0] y1r = lo_y ? (y_lo <<< 1) - y0 : y0;
  wire signed [W-1:0] vy_l = (lo_y && vy_s4[W-1]) ? -vy_s4 : vy_s4;
  wire hi_y = y1r > y_hi;
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [EW-1:0] y2r = hi_y ? (y_hi <<< 1) - y1r : y1r;
  /* verilator lint_on UNUSEDSIGNAL */
  wire signed [W-1:0] vy_h = (hi_y && !vy_l[W-1] && vy_l != 0) ? -vy_l : vy_l;
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [EW-1:0] xr = xg2 - $signed(xb_s4);  // within XW bits for x_base in [0, width]
  /* verilator lint_on UNUSEDSIGNAL */
  always @(posedge clk) begin
    out_valid <= v_s4;
    x_o <= rf_s4 ? xr[XW-1:0] : {{(XW - W){x_s4[W-1]}}, x_s4};
    y_o <= rf_s4 ? y2r[XW-1:0] : {{(XW - W){y_s4[W-1]}}, y_s4};
    vx_o <= rf_s4 ? vx_h : vx_s4;
    vy_o <= rf_s4 ? vy_h : vy_s4;
    theta_o <= th_s4;
    w_o <= w_s4;
    sat_v <= sv_s4;
    sat_w <= sw_s4;
    sat_pos <= sp_s4;
  end
endmodule

// detail::damp: f - alpha |f| sign(v); f itself when v = 0, f = 0 or alpha = 0 (then neither
// step runs, and neither can saturate). sat_kcm: the KCM's saturation, sat_sum: the sum's.
module mu_damp #(
  parameter W = 16, parameter VF = 18, parameter RAWW = 17, parameter RAW = 0, parameter KF = 0,
  parameter MODE = `DP_RND_INF
) (
  input  wire signed [W-1:0] f,
  input  wire signed [W-1:0] v,
  output wire signed [W-1:0] q,
  output wire sat_kcm,
  output wire sat_sum
);
  wire signed [W:0] af = f[W-1] ? -$signed({f[W-1], f}) : $signed({f[W-1], f});
  wire signed [W-1:0] a;
  wire s_a;
  dp_kcm #(.IW(W + 1), .VF(VF), .RAWW(RAWW), .RAW(RAW), .KF(KF), .OF(VF), .OW(W), .MODE(MODE))
    u_a (.v(af), .q(a), .sat(s_a));
  wire signed [W:0] sum = v[W-1] ? $signed(f) + $signed(a) : $signed(f) - $signed(a);
  wire signed [W-1:0] s;
  wire s_s;
  dp_sat #(.IW(W + 1), .OW(W)) u_s (.v(sum), .q(s), .sat(s_s));
  wire take = (v != 0) && (f != 0) && (RAW != 0);
  assign q = take ? s : f;
  assign sat_kcm = take & s_a;
  assign sat_sum = take & s_s;
endmodule
