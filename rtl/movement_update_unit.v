// Movement update unit (paper section 4.3.4, Fig. 6; the model: hw::move_particle in
// sc_models/datapath/units.hpp): Cundall's local damping f - alpha |f| sign(v), gravity, the
// new velocities, the position increment re-quantised from the velocity format (MOVE_MODE,
// fpga.movement_rounding), the angle in binary degrees (omega_to_angle, wrapping at the word)
// and the reflecting walls (reflect = 1 when physics.walls = reflect; x_base, width,
// half_height as the control unit's registers).
//
// One result per clock, six per particle (Eq. 8's 6M: vx, vy, w, x, y, theta, in that order):
// the three pipelines of Fig. 6, (x, vx), (y, vy) and (theta, w), share one datapath, each of
// its parts (the |f| and gravity step, the damping KCM and sum, the velocity adder, the
// position adder, the wall mirror) taking the particle's items one after another. Initiation
// interval 6 clocks (in_ready: the unit takes a particle at an edge where in_valid and
// in_ready are both 1), latency 7 clocks (operands sampled at edge 1, outputs registered at
// edge 7, out_valid with them). The operands are held in stage 1's registers for the six
// clocks; slot_s1 counts the clocks (0..5) after the edge that sampled them:
//   slot 0..2  stage 2: item k = slot (fx, fy - gravity saturated, M) and its |f|
//   slot 1..3  stage 3: the alpha KCM and the damped force of item slot - 1
//   slot 2..4  stage 4: the new velocity of item slot - 2 (vx, vy; w + 4 M for w)
//   slot 3..5  stage 5: the position x, y (re-quantised velocity, saturated) or the angle
//              (omega_to_angle KCM, wrapped) of item slot - 3, each with its new velocity
//   slot 4..5  stage 6: the walls of x (slot 4; registered) and of y (slot 5); the outputs
//              are registered at the end of slot 5 (edge 7), as the next particle is sampled.
// Every part of the datapath serves one particle at a time: its result of one particle is
// used before its next result is written (vx_s4 is written in slot 2 and read up to slot 5).
// sat_v, sat_w, sat_pos: the saturations of this particle, counted as hw::Sat::mu_v, mu_omega
// and mu_pos count them.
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
  output wire in_ready,
  input  wire signed [W-1:0] x, y, theta, vx, vy, w,
  input  wire signed [W-1:0] fx, fy, m,
  input  wire signed [XW-1:0] x_base, width, half_height,
  input  wire reflect,
  output reg  out_valid = 1'b0,
  output reg  signed [XW-1:0] x_o, y_o,
  output reg  signed [W-1:0] theta_o, vx_o, vy_o, w_o,
  output reg  [2:0] sat_v,
  output reg  [1:0] sat_w,
  output reg  [1:0] sat_pos
);
  localparam RAWW = W + 1;  // a KCM constant: at most 2^(W-1) - 1 (fx::Kcm::make), unsigned here
  localparam signed [W:0] G = GRAVITY;
  localparam signed [XW+3:0] R = 1 <<< (PF - 1);

  // Stage 1: the particle's operands, held for its six clocks, and the slot counter.
  reg act_s1 = 1'b0;  // a particle is in the unit
  reg [2:0] slot_s1 = 3'd0;
  assign in_ready = !act_s1 || slot_s1 == 3'd5;
  wire take = in_valid && in_ready;
  reg signed [W-1:0] x_s1, y_s1, th_s1, vx_s1, vy_s1, w_s1, fx_s1, fy_s1, m_s1;
  reg signed [XW-1:0] xb_s1, wd_s1, hh_s1;
  reg rf_s1;
  always @(posedge clk) begin
    if (take) begin
      {x_s1, y_s1, th_s1, vx_s1, vy_s1, w_s1} <= {x, y, theta, vx, vy, w};
      {fx_s1, fy_s1, m_s1} <= {fx, fy, m};
      {xb_s1, wd_s1, hh_s1, rf_s1} <= {x_base, width, half_height, reflect};
    end
    act_s1 <= take || (act_s1 && slot_s1 != 3'd5);
    slot_s1 <= take ? 3'd0 : (act_s1 && slot_s1 != 3'd5 ? slot_s1 + 3'd1 : slot_s1);
  end
  wire [5:0] at;  // at[k]: slot k of a particle
  genvar gk;
  generate
    for (gk = 0; gk < 6; gk = gk + 1) begin : g_at
      assign at[gk] = act_s1 && slot_s1 == gk;
    end
  endgenerate

  // Stage 2 (slots 0..2): the item's force (fy - gravity saturated: mu_v) and velocity, |f|.
  wire signed [W-1:0] f_sel = at[0] ? fx_s1 : (at[1] ? fy_s1 : m_s1);
  wire signed [W-1:0] v_sel = at[0] ? vx_s1 : (at[1] ? vy_s1 : w_s1);
  wire signed [W:0] fg_wide = $signed(f_sel) - (at[1] ? G : $signed({(W + 1){1'b0}}));
  wire signed [W-1:0] fg;
  wire s_fg;
  dp_sat #(.IW(W + 1), .OW(W)) u_fg (.v(fg_wide), .q(fg), .sat(s_fg));
  wire signed [W-1:0] f1 = at[1] ? fg : f_sel;  // only fy - gravity is saturated (the model)
  reg signed [W-1:0] f_s2, v_s2;
  reg signed [W:0] af_s2;
  reg sfg_s2;
  always @(posedge clk) begin
    f_s2 <= f1;
    af_s2 <= f1[W-1] ? -$signed({f1[W-1], f1}) : $signed({f1[W-1], f1});
    v_s2 <= v_sel;
    sfg_s2 <= at[1] & s_fg;
  end

  // Stage 3 (slots 1..3): detail::damp: f when v = 0 or f = 0 or alpha = 0; else
  // f -+ alpha |f|, each step saturated (mu_v, mu_omega).
  wire signed [W-1:0] fd;
  wire s_a, s_s;
  mu_damp #(.W(W), .VF(VF), .RAWW(RAWW), .RAW(ALPHA_RAW), .KF(ALPHA_F), .MODE(PROD_MODE))
    u_damp (.f(f_s2), .af(af_s2), .v(v_s2), .q(fd), .sat_kcm(s_a), .sat_sum(s_s));
  reg signed [W-1:0] fd_s3, v_s3;
  reg [1:0] sc_s3;  // the item's saturations so far
  always @(posedge clk) begin
    fd_s3 <= fd;
    v_s3 <= v_s2;
    sc_s3 <= {1'b0, sfg_s2} + {1'b0, s_a} + {1'b0, s_s};
  end

  // Stage 4 (slots 2..4): v + damped force (vx, vy: mu_v), w + 4 M (mu_omega).
  wire signed [W+2:0] vsum = $signed(v_s3) + (at[4] ? ($signed(fd_s3) <<< 2) : $signed(fd_s3));
  wire signed [W-1:0] vn;
  wire s_vn;
  dp_sat #(.IW(W + 3), .OW(W)) u_vn (.v(vsum), .q(vn), .sat(s_vn));
  wire [2:0] sc_item = {1'b0, sc_s3} + {2'b00, s_vn};
  reg signed [W-1:0] vx_s4, vy_s4, w_s4;
  reg [1:0] svx_s4, sw_s4;
  reg [2:0] svy_s4;
  always @(posedge clk) begin
    if (at[2]) {vx_s4, svx_s4} <= {vn, sc_item[1:0]};
    if (at[3]) {vy_s4, svy_s4} <= {vn, sc_item};
    if (at[4]) {w_s4, sw_s4} <= {vn, sc_item[1:0]};
  end

  // Stage 5 (slots 3..5): x + vx re-quantised to the position format (mu_pos), y the same;
  // theta + w omega_to_angle, wrapped at the word: one adder for the three.
  localparam SH = VF - PF;
  localparam DW = (SH > 0) ? W + 1 - SH : W - SH;  // the position increment
  localparam SW = (DW > W ? DW : W) + 1;
  wire signed [DW-1:0] dp;
  dp_requant #(.IW(W), .SHIFT(SH), .MODE(MOVE_MODE), .OW(DW)) u_dp (.v(at[3] ? vx_s4 : vy_s4), .q(dp));
  localparam signed [RAWW-1:0] O2A_K = O2A_RAW;
  wire signed [W+RAWW-1:0] wp = $signed(w_s4) * O2A_K;
  localparam TW = (O2A_F > 0) ? W + RAWW + 1 - O2A_F : W + RAWW - O2A_F;
  wire signed [TW-1:0] dth;
  dp_requant #(.IW(W + RAWW), .SHIFT(O2A_F), .MODE(PROD_MODE), .OW(TW)) u_dth (.v(wp), .q(dth));
  localparam TXW = TW > W ? TW : W;
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [TXW-1:0] dth_x = dth;  // only its low W bits reach the wrapped angle (fx::wrap)
  /* verilator lint_on UNUSEDSIGNAL */
  wire signed [W-1:0] p_base = at[3] ? x_s1 : (at[4] ? y_s1 : th_s1);
  wire signed [SW-1:0] p_inc = at[5] ? $signed(dth_x[W-1:0]) : $signed(dp);
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [SW-1:0] psum = $signed(p_base) + p_inc;  // the angle keeps its low W bits
  /* verilator lint_on UNUSEDSIGNAL */
  wire signed [W-1:0] pn;
  wire s_pn;
  dp_sat #(.IW(SW), .OW(W)) u_pn (.v(psum), .q(pn), .sat(s_pn));
  reg signed [W-1:0] x_s5, y_s5;
  reg spx_s5, spy_s5;
  always @(posedge clk) begin
    if (at[3]) {x_s5, spx_s5} <= {pn, s_pn};
    if (at[4]) {y_s5, spy_s5} <= {pn, s_pn};
  end

  // Stage 6 (slots 4, 5): the reflecting walls (detail::reflect_low, reflect_high): the centre
  // mirrored back inside [R, width - R] (x in the domain, x_base + x) and [R - h/2, h/2 - R],
  // the velocity turned inwards; one mirror for both.
  localparam EW = XW + 4;
  wire signed [EW-1:0] m_off = at[4] ? $signed(xb_s1) : $signed({EW{1'b0}});
  wire signed [EW-1:0] m_lo = at[4] ? R : R - $signed(hh_s1);
  wire signed [EW-1:0] m_hi = at[4] ? $signed(wd_s1) - R : $signed(hh_s1) - R;
  wire signed [W-1:0] m_v = at[4] ? vx_s4 : vy_s4;
  wire signed [EW-1:0] g0 = m_off + (at[4] ? $signed(x_s5) : $signed(y_s5));
  wire lo_hit = g0 < m_lo;
  wire signed [EW-1:0] g1 = lo_hit ? (m_lo <<< 1) - g0 : g0;
  wire signed [W-1:0] v_l = (lo_hit && m_v[W-1]) ? -m_v : m_v;
  wire hi_hit = g1 > m_hi;
  wire signed [EW-1:0] g2 = hi_hit ? (m_hi <<< 1) - g1 : g1;
  wire signed [W-1:0] v_h = (hi_hit && !v_l[W-1] && v_l != 0) ? -v_l : v_l;
  /* verilator lint_off UNUSEDSIGNAL */
  wire signed [EW-1:0] g_r = g2 - m_off;  // within XW bits for x_base in [0, width]
  /* verilator lint_on UNUSEDSIGNAL */
  reg signed [XW-1:0] xw_s6;
  reg signed [W-1:0] vxw_s6;
  always @(posedge clk) begin
    if (at[4]) {xw_s6, vxw_s6} <= {g_r[XW-1:0], v_h};
  end

  // Outputs (edge 7, the end of slot 5).
  always @(posedge clk) begin
    out_valid <= at[5];
    if (at[5]) begin
      x_o <= rf_s1 ? xw_s6 : {{(XW - W){x_s5[W-1]}}, x_s5};
      vx_o <= rf_s1 ? vxw_s6 : vx_s4;
      y_o <= rf_s1 ? g_r[XW-1:0] : {{(XW - W){y_s5[W-1]}}, y_s5};
      vy_o <= rf_s1 ? v_h : vy_s4;
      theta_o <= psum[W-1:0];
      w_o <= w_s4;
      sat_v <= {1'b0, svx_s4} + svy_s4;
      sat_w <= sw_s4;
      sat_pos <= {1'b0, spx_s5} + {1'b0, spy_s5};
    end
  end
endmodule

// detail::damp: f - alpha |f| sign(v); f itself when v = 0, f = 0 or alpha = 0 (then neither
// step runs, and neither can saturate). af = |f| (W + 1 bits). sat_kcm: the KCM's saturation,
// sat_sum: the sum's.
module mu_damp #(
  parameter W = 16, parameter VF = 18, parameter RAWW = 17, parameter RAW = 0, parameter KF = 0,
  parameter MODE = `DP_RND_INF
) (
  input  wire signed [W-1:0] f,
  input  wire signed [W:0] af,
  input  wire signed [W-1:0] v,
  output wire signed [W-1:0] q,
  output wire sat_kcm,
  output wire sat_sum
);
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
