// Force update unit (paper section 4.3.3, Fig. 5; the model: hw::force_contact in
// sc_models/datapath/units.hpp), one contact from particle i's side per clock: the squared
// distance, the distance from a look-up table instead of a square root (hw::make_constants'
// table, computed here by the same rule), the unit normal by division, the relative normal and
// tangential velocities, the normal spring and dashpot (KCMs kn, cn), the shear spring (kt)
// with the Coulomb limit (mu), the tangential dashpot (ct) limited again, and the force on i.
//
// Latency 11 + DIV_STAGES clocks (operands sampled at edge 1, results registered at the last
// stage's edge): 16 at the default formats, 18 at a 20-bit word (33 quotient bits, 7 divider
// stages); initiation interval 1 (a new pair every clock once the pipeline is full).
//   s1  |dx|, |dy| < 2R (the bounding box again), their squares; dv saturated; R (wi + wj)
//   s2  d^2, touching = d^2 < (2R)^2, the table's address d^2 >> (2 PF - LUT_BITS)
//   s3  the table (a ROM with a registered read): the distance d
//   s4 .. s8  two dividers, |dx| 2^(NF+1) / d and |dy| 2^(NF+1) / d: NB = PF + NF + 1
//       quotient bits, DIV_BITS per stage, DIV_STAGES = ceil(NB / DIV_BITS) stages
//   s9  the unit normal rounded, saturated, signed; kn delta
//   s10 the four products of dv and n
//   s11 vn, and (dvy nx - dvx ny)
//   s12 vt = (dvy nx - dvx ny) - R (wi + wj); cn vn
//   s13 fn = kn delta - cn vn, at least 0; kt vt, ct vt
//   s14 the limit mu fn; fs_old + kt vt; fn nx, fn ny
//   s15 fs and ft = fs + ct vt, each within the limit
//   s16 ft ny, ft nx, and the force on i: -fn n + ft t (t = (-ny, nx)), registered
// The stage numbers are those of DIV_STAGES = 5 (25 quotient bits at DIV_BITS = 5, the default
// formats); registers are named NAME_sN after their stage.
// fx::div's rounding is built for PROD_MODE = rnd_inf (the only one hw::Formats uses).
// Outputs are 0 for a pair that does not touch (the model's ContactOut{}), with no saturations.
// sat_*: this contact's saturations, counted as hw::Sat::fu_dv, fu_normal, fu_fn, fu_fs,
// fu_ft and fu_fsum count them.
//
// W: the word; PF, VF: position and velocity fraction bits, NF = W - 2 those of the normal;
// DW: the width of dx and dy (differences of global positions); LUT_BITS: the table's address
// bits; *_RAW, *_F: the KCMs' constants (fx::Kcm, raw / 2^F); PROD_MODE: the products' rounding.
`include "dp_lib.v"
module force_update_unit #(
  parameter W = 16, parameter PF = 10, parameter VF = 18, parameter DW = 24,
  parameter LUT_BITS = 10, parameter PROD_MODE = `DP_RND_INF,
  parameter KN_RAW = 0, parameter KN_F = 0, parameter KT_RAW = 0, parameter KT_F = 0,
  parameter CN_RAW = 0, parameter CN_F = 0, parameter CT_RAW = 0, parameter CT_F = 0,
  parameter MU_RAW = 0, parameter MU_F = 0,
  parameter DIV_BITS = 5
) (
  input  wire clk,
  input  wire in_valid,
  input  wire signed [DW-1:0] dx, dy,
  input  wire signed [W:0] dvx, dvy,
  input  wire signed [W-1:0] wi, wj, fs_old,
  output reg  out_valid,
  output reg  touching,
  output reg  signed [W-1:0] fn, fs, fx, fy, m,
  output reg  [3:0] sat_dv,
  output reg  [1:0] sat_normal, sat_fn, sat_fs, sat_ft,
  output reg  [2:0] sat_fsum
);
  localparam NF = W - 2;
  localparam RAWW = W + 1;             // KCM constants: at most 2^(W-1) - 1, unsigned
  localparam LUT_SHIFT = 2 * PF - LUT_BITS;
  localparam NB = PF + NF + 1;         // the dividend |dx| 2^(NF+1): PF + NF + 1 bits
  localparam signed [DW-1:0] D = 1 <<< PF;

  // ---- s1
  wire in_x = (dx > -D) && (dx < D);
  wire in_y = (dy > -D) && (dy < D);
  /* verilator lint_off UNUSEDSIGNAL */
  wire [DW-1:0] adx = dx[DW-1] ? -dx : dx;  // within the box only the low PF bits matter
  wire [DW-1:0] ady = dy[DW-1] ? -dy : dy;
  /* verilator lint_on UNUSEDSIGNAL */
  wire signed [W-1:0] dvx_q, dvy_q, spin_q;
  wire s_dvx, s_dvy, s_spin;
  dp_sat #(.IW(W + 1), .OW(W)) u_dvx (.v(dvx), .q(dvx_q), .sat(s_dvx));
  dp_sat #(.IW(W + 1), .OW(W)) u_dvy (.v(dvy), .q(dvy_q), .sat(s_dvy));
  dp_quant #(.IW(W + 1), .SHIFT(1), .MODE(PROD_MODE), .OW(W)) u_spin
    (.v($signed(wi) + $signed(wj)), .q(spin_q), .sat(s_spin));
  reg v_s1 = 1'b0;
  reg box_s1, nx_neg_s1, ny_neg_s1;
  reg [PF-1:0] ax_s1, ay_s1;
  reg [2*PF-1:0] sqx_s1, sqy_s1;
  reg signed [W-1:0] dvx_s1, dvy_s1, spin_s1, fso_s1;
  reg [1:0] sdv_s1;
  always @(posedge clk) begin
    v_s1 <= in_valid;
    box_s1 <= in_x & in_y;
    nx_neg_s1 <= dx[DW-1];
    ny_neg_s1 <= dy[DW-1];
    ax_s1 <= adx[PF-1:0];
    ay_s1 <= ady[PF-1:0];
    sqx_s1 <= adx[PF-1:0] * adx[PF-1:0];
    sqy_s1 <= ady[PF-1:0] * ady[PF-1:0];
    {dvx_s1, dvy_s1, spin_s1, fso_s1} <= {dvx_q, dvy_q, spin_q, fs_old};
    sdv_s1 <= {1'b0, s_dvx} + {1'b0, s_dvy} + {1'b0, s_spin};
  end

  // ---- s2
  wire [2*PF:0] d2 = {1'b0, sqx_s1} + {1'b0, sqy_s1};
  reg v_s2 = 1'b0;
  reg t_s2, nx_neg_s2, ny_neg_s2;
  reg [PF-1:0] ax_s2, ay_s2;
  reg [LUT_BITS-1:0] addr_s2;
  reg signed [W-1:0] dvx_s2, dvy_s2, spin_s2, fso_s2;
  reg [1:0] sdv_s2;
  always @(posedge clk) begin
    v_s2 <= v_s1;
    t_s2 <= box_s1 && !d2[2*PF];  // d^2 < 2^(2 PF) = (2R)^2
    addr_s2 <= d2[2*PF-1:LUT_SHIFT];
    {nx_neg_s2, ny_neg_s2, ax_s2, ay_s2} <= {nx_neg_s1, ny_neg_s1, ax_s1, ay_s1};
    {dvx_s2, dvy_s2, spin_s2, fso_s2, sdv_s2} <= {dvx_s1, dvy_s1, spin_s1, fso_s1, sdv_s1};
  end

  // ---- s3: the distance table. Entry i: round(sqrt((i + 1/2) 2^LUT_SHIFT)), at least 1
  // (hw::make_constants), from the integer square root of 4 (i + 1/2) 2^LUT_SHIFT.
  function [PF:0] lut_entry(input integer i);
    reg [63:0] x4, r, b;
    begin
      x4 = (64'd4 * i + 64'd2) << LUT_SHIFT;
      r = 0;
      // floor(sqrt(x4)) bit by bit
      for (b = 64'd1 << 31; b != 0; b = b >> 1)
        if ((r | b) * (r | b) <= x4) r = r | b;
      r = (r + 1) >> 1;  // round(sqrt(d2)) = floor((floor(2 sqrt(d2)) + 1) / 2)
      lut_entry = (r == 0) ? 1 : r[PF:0];
    end
  endfunction
  reg [PF:0] lut [0:(1 << LUT_BITS) - 1];
  integer li;
  initial for (li = 0; li < (1 << LUT_BITS); li = li + 1) lut[li] = lut_entry(li);
  reg v_s3 = 1'b0;
  reg t_s3, nx_neg_s3, ny_neg_s3;
  reg [PF-1:0] ax_s3, ay_s3;
  reg [PF:0] dist_s3;
  reg signed [W-1:0] dvx_s3, dvy_s3, spin_s3, fso_s3;
  reg [1:0] sdv_s3;
  always @(posedge clk) begin
    v_s3 <= v_s2;
    dist_s3 <= lut[addr_s2];
    {t_s3, nx_neg_s3, ny_neg_s3, ax_s3, ay_s3} <= {t_s2, nx_neg_s2, ny_neg_s2, ax_s2, ay_s2};
    {dvx_s3, dvy_s3, spin_s3, fso_s3, sdv_s3} <= {dvx_s2, dvy_s2, spin_s2, fso_s2, sdv_s2};
  end

  // ---- s4 .. s3 + ceil(NB / DIV_BITS): the dividers, with what the later stages need alongside.
  localparam SBW = 1 + 2 + (PF + 1) + 4 * W + 2;
  wire [SBW-1:0] sb_in = {t_s3, nx_neg_s3, ny_neg_s3, dist_s3, dvx_s3, dvy_s3, spin_s3, fso_s3, sdv_s3};
  wire [SBW-1:0] sb_out;
  wire [NB-1:0] qx, qy;
  wire v_div;
  fu_divider #(.NB(NB), .DBW(PF + 1), .BITS(DIV_BITS), .SBW(SBW + 1)) u_divx
    (.clk(clk), .num({ax_s3, {(NF + 1){1'b0}}}), .den(dist_s3), .sb_in({v_s3, sb_in}),
     .q(qx), .sb_out({v_div, sb_out}));
  fu_divider #(.NB(NB), .DBW(PF + 1), .BITS(DIV_BITS), .SBW(1)) u_divy
    (.clk(clk), .num({ay_s3, {(NF + 1){1'b0}}}), .den(dist_s3), .sb_in(1'b0), .q(qy),
     /* verilator lint_off PINCONNECTEMPTY */ .sb_out() /* verilator lint_on PINCONNECTEMPTY */);
  wire t_d, nx_neg_d, ny_neg_d;
  wire [PF:0] dist_d;
  wire signed [W-1:0] dvx_d, dvy_d, spin_d, fso_d;
  wire [1:0] sdv_d;
  assign {t_d, nx_neg_d, ny_neg_d, dist_d, dvx_d, dvy_d, spin_d, fso_d, sdv_d} = sb_out;

  // ---- n: the unit normal (fx::div at rnd_inf: |q| = floor((2 |a| 2^NF / d + 1) / 2), then
  // saturated, then signed), and kn delta.
  wire signed [W-1:0] nx_q, ny_q;
  wire s_nx, s_ny;
  fu_normal #(.NB(NB), .W(W)) u_nx (.q2(qx), .neg(nx_neg_d), .n(nx_q), .sat(s_nx));
  fu_normal #(.NB(NB), .W(W)) u_ny (.q2(qy), .neg(ny_neg_d), .n(ny_q), .sat(s_ny));
  wire signed [PF+1:0] delta = $signed({1'b0, D[PF:0]}) - $signed({1'b0, dist_d});
  wire signed [W-1:0] knd_q;
  wire s_knd;
  dp_kcm #(.IW(PF + 2), .VF(PF), .RAWW(RAWW), .RAW(KN_RAW), .KF(KN_F), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_kn (.v(delta), .q(knd_q), .sat(s_knd));
  reg v_s9 = 1'b0;
  reg t_s9;
  reg signed [W-1:0] nx_s9, ny_s9, knd_s9, dvx_s9, dvy_s9, spin_s9, fso_s9;
  reg [1:0] sdv_s9, snorm_s9;
  reg sfn_s9;
  always @(posedge clk) begin
    v_s9 <= v_div;
    t_s9 <= t_d;
    {nx_s9, ny_s9, knd_s9} <= {nx_q, ny_q, knd_q};
    {dvx_s9, dvy_s9, spin_s9, fso_s9, sdv_s9} <= {dvx_d, dvy_d, spin_d, fso_d, sdv_d};
    snorm_s9 <= {1'b0, s_nx} + {1'b0, s_ny};
    sfn_s9 <= s_knd;
  end

  // ---- p: dv . n products
  wire signed [W-1:0] p_xx, p_yy, p_yx, p_xy;  // dvx nx, dvy ny, dvy nx, dvx ny
  wire s_xx, s_yy, s_yx, s_xy;
  dp_mul #(.AW(W), .BW(W), .AF(VF), .BF(NF), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_pxx (.a(dvx_s9), .b(nx_s9), .q(p_xx), .sat(s_xx)),
    u_pyy (.a(dvy_s9), .b(ny_s9), .q(p_yy), .sat(s_yy)),
    u_pyx (.a(dvy_s9), .b(nx_s9), .q(p_yx), .sat(s_yx)),
    u_pxy (.a(dvx_s9), .b(ny_s9), .q(p_xy), .sat(s_xy));
  reg v_s10 = 1'b0;
  reg t_s10;
  reg signed [W-1:0] pxx_s10, pyy_s10, pyx_s10, pxy_s10, nx_s10, ny_s10, knd_s10, spin_s10, fso_s10;
  reg [3:0] sdv_s10;
  reg [1:0] snorm_s10;
  reg sfn_s10;
  always @(posedge clk) begin
    v_s10 <= v_s9;
    t_s10 <= t_s9;
    {pxx_s10, pyy_s10, pyx_s10, pxy_s10} <= {p_xx, p_yy, p_yx, p_xy};
    {nx_s10, ny_s10, knd_s10, spin_s10, fso_s10} <= {nx_s9, ny_s9, knd_s9, spin_s9, fso_s9};
    sdv_s10 <= {2'b00, sdv_s9} + {3'b000, s_xx} + {3'b000, s_yy} + {3'b000, s_yx} + {3'b000, s_xy};
    {snorm_s10, sfn_s10} <= {snorm_s9, sfn_s9};
  end

  // ---- v: vn = dvx nx + dvy ny; vt1 = dvy nx - dvx ny
  wire signed [W-1:0] vn_q, vt1_q;
  wire s_vn, s_vt1;
  dp_sat #(.IW(W + 1), .OW(W)) u_vn (.v($signed(pxx_s10) + $signed(pyy_s10)), .q(vn_q), .sat(s_vn));
  dp_sat #(.IW(W + 1), .OW(W)) u_vt1 (.v($signed(pyx_s10) - $signed(pxy_s10)), .q(vt1_q), .sat(s_vt1));
  reg v_s11 = 1'b0;
  reg t_s11;
  reg signed [W-1:0] vn_s11, vt1_s11, nx_s11, ny_s11, knd_s11, spin_s11, fso_s11;
  reg [3:0] sdv_s11;
  reg [1:0] snorm_s11;
  reg sfn_s11;
  always @(posedge clk) begin
    v_s11 <= v_s10;
    t_s11 <= t_s10;
    {vn_s11, vt1_s11} <= {vn_q, vt1_q};
    {nx_s11, ny_s11, knd_s11, spin_s11, fso_s11} <= {nx_s10, ny_s10, knd_s10, spin_s10, fso_s10};
    sdv_s11 <= sdv_s10 + {3'b000, s_vn} + {3'b000, s_vt1};
    {snorm_s11, sfn_s11} <= {snorm_s10, sfn_s10};
  end

  // ---- t: vt = vt1 - R (wi + wj); cn vn
  wire signed [W-1:0] vt_q, cnv_q;
  wire s_vt, s_cnv;
  dp_sat #(.IW(W + 1), .OW(W)) u_vt (.v($signed(vt1_s11) - $signed(spin_s11)), .q(vt_q), .sat(s_vt));
  dp_kcm #(.IW(W), .VF(VF), .RAWW(RAWW), .RAW(CN_RAW), .KF(CN_F), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_cn (.v(vn_s11), .q(cnv_q), .sat(s_cnv));
  reg v_s12 = 1'b0;
  reg t_s12;
  reg signed [W-1:0] vt_s12, cnv_s12, nx_s12, ny_s12, knd_s12, fso_s12;
  reg [3:0] sdv_s12;
  reg [1:0] snorm_s12, sfn_s12;
  always @(posedge clk) begin
    v_s12 <= v_s11;
    t_s12 <= t_s11;
    {vt_s12, cnv_s12} <= {vt_q, cnv_q};
    {nx_s12, ny_s12, knd_s12, fso_s12} <= {nx_s11, ny_s11, knd_s11, fso_s11};
    sdv_s12 <= sdv_s11 + {3'b000, s_vt};
    snorm_s12 <= snorm_s11;
    sfn_s12 <= {1'b0, sfn_s11} + {1'b0, s_cnv};
  end

  // ---- f: fn = max(0, kn delta - cn vn); kt vt, ct vt
  wire signed [W-1:0] fn_q, ktv_q, ctv_q;
  wire s_fn, s_ktv, s_ctv;
  dp_sat #(.IW(W + 1), .OW(W)) u_fn (.v($signed(knd_s12) - $signed(cnv_s12)), .q(fn_q), .sat(s_fn));
  dp_kcm #(.IW(W), .VF(VF), .RAWW(RAWW), .RAW(KT_RAW), .KF(KT_F), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_kt (.v(vt_s12), .q(ktv_q), .sat(s_ktv));
  dp_kcm #(.IW(W), .VF(VF), .RAWW(RAWW), .RAW(CT_RAW), .KF(CT_F), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_ct (.v(vt_s12), .q(ctv_q), .sat(s_ctv));
  reg v_s13 = 1'b0;
  reg t_s13;
  reg signed [W-1:0] fn_s13, ktv_s13, ctv_s13, nx_s13, ny_s13, fso_s13;
  reg [3:0] sdv_s13;
  reg [1:0] snorm_s13, sfn_s13, sfs_s13;
  reg sft_s13;
  always @(posedge clk) begin
    v_s13 <= v_s12;
    t_s13 <= t_s12;
    fn_s13 <= fn_q[W-1] ? {W{1'b0}} : fn_q;
    {ktv_s13, ctv_s13} <= {ktv_q, ctv_q};
    {nx_s13, ny_s13, fso_s13} <= {nx_s12, ny_s12, fso_s12};
    {sdv_s13, snorm_s13} <= {sdv_s12, snorm_s12};
    sfn_s13 <= sfn_s12 + {1'b0, s_fn};
    sfs_s13 <= {1'b0, s_ktv};
    sft_s13 <= s_ctv;
  end

  // ---- l: the Coulomb limit mu fn; fs_old + kt vt; fn nx, fn ny
  wire signed [W-1:0] lim_q, fsr_q, fnx_q, fny_q;
  wire s_lim, s_fsr, s_fnx, s_fny;
  dp_kcm #(.IW(W), .VF(VF), .RAWW(RAWW), .RAW(MU_RAW), .KF(MU_F), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_mu (.v(fn_s13), .q(lim_q), .sat(s_lim));
  dp_sat #(.IW(W + 1), .OW(W)) u_fsr (.v($signed(fso_s13) + $signed(ktv_s13)), .q(fsr_q), .sat(s_fsr));
  dp_mul #(.AW(W), .BW(W), .AF(VF), .BF(NF), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_fnx (.a(fn_s13), .b(nx_s13), .q(fnx_q), .sat(s_fnx)),
    u_fny (.a(fn_s13), .b(ny_s13), .q(fny_q), .sat(s_fny));
  reg v_s14 = 1'b0;
  reg t_s14;
  reg signed [W-1:0] lim_s14, fsr_s14, fnx_s14, fny_s14, fn_s14, ctv_s14, nx_s14, ny_s14;
  reg [3:0] sdv_s14;
  reg [1:0] snorm_s14, sfn_s14, sfs_s14, sfsum_s14;
  reg sft_s14;
  always @(posedge clk) begin
    v_s14 <= v_s13;
    t_s14 <= t_s13;
    {lim_s14, fsr_s14, fnx_s14, fny_s14} <= {lim_q, fsr_q, fnx_q, fny_q};
    {fn_s14, ctv_s14, nx_s14, ny_s14} <= {fn_s13, ctv_s13, nx_s13, ny_s13};
    {sdv_s14, snorm_s14, sfn_s14, sft_s14} <= {sdv_s13, snorm_s13, sfn_s13, sft_s13};
    sfs_s14 <= sfs_s13 + {1'b0, s_lim} + {1'b0, s_fsr};
    sfsum_s14 <= {1'b0, s_fnx} + {1'b0, s_fny};
  end

  // ---- c: fs and ft = fs + ct vt, each clamped to [-limit, limit]
  wire signed [W-1:0] nlim = -lim_s14;
  wire signed [W-1:0] fs_c = (fsr_s14 > lim_s14) ? lim_s14 : ((fsr_s14 < nlim) ? nlim : fsr_s14);
  wire signed [W-1:0] ftr_q;
  wire s_ftr;
  dp_sat #(.IW(W + 1), .OW(W)) u_ftr (.v($signed(fs_c) + $signed(ctv_s14)), .q(ftr_q), .sat(s_ftr));
  wire signed [W-1:0] ft_c = (ftr_q > lim_s14) ? lim_s14 : ((ftr_q < nlim) ? nlim : ftr_q);
  reg v_s15 = 1'b0;
  reg t_s15;
  reg signed [W-1:0] fs_s15, ft_s15, fnx_s15, fny_s15, fn_s15, nx_s15, ny_s15;
  reg [3:0] sdv_s15;
  reg [1:0] snorm_s15, sfn_s15, sfs_s15, sft_s15;
  reg [2:0] sfsum_s15;
  always @(posedge clk) begin
    v_s15 <= v_s14;
    t_s15 <= t_s14;
    {fs_s15, ft_s15} <= {fs_c, ft_c};
    {fnx_s15, fny_s15, fn_s15, nx_s15, ny_s15} <= {fnx_s14, fny_s14, fn_s14, nx_s14, ny_s14};
    {sdv_s15, snorm_s15, sfn_s15, sfs_s15} <= {sdv_s14, snorm_s14, sfn_s14, sfs_s14};
    sft_s15 <= {1'b0, sft_s14} + {1'b0, s_ftr};
    sfsum_s15 <= {1'b0, sfsum_s14};
  end

  // ---- o: ft ny, ft nx; fx = -fn nx - ft ny, fy = -fn ny + ft nx
  wire signed [W-1:0] fty_q, ftx_q, fx_q, fy_q;
  wire s_fty, s_ftx, s_fx, s_fy;
  dp_mul #(.AW(W), .BW(W), .AF(VF), .BF(NF), .OF(VF), .OW(W), .MODE(PROD_MODE))
    u_fty (.a(ft_s15), .b(ny_s15), .q(fty_q), .sat(s_fty)),
    u_ftx (.a(ft_s15), .b(nx_s15), .q(ftx_q), .sat(s_ftx));
  dp_sat #(.IW(W + 1), .OW(W)) u_fx (.v(-$signed(fnx_s15) - $signed(fty_q)), .q(fx_q), .sat(s_fx));
  dp_sat #(.IW(W + 1), .OW(W)) u_fy (.v(-$signed(fny_s15) + $signed(ftx_q)), .q(fy_q), .sat(s_fy));
  always @(posedge clk) begin
    out_valid <= v_s15;
    touching <= t_s15;
    fn <= t_s15 ? fn_s15 : {W{1'b0}};
    fs <= t_s15 ? fs_s15 : {W{1'b0}};
    fx <= t_s15 ? fx_q : {W{1'b0}};
    fy <= t_s15 ? fy_q : {W{1'b0}};
    m <= t_s15 ? ft_s15 : {W{1'b0}};
    sat_dv <= t_s15 ? sdv_s15 : 4'd0;
    sat_normal <= t_s15 ? snorm_s15 : 2'd0;
    sat_fn <= t_s15 ? sfn_s15 : 2'd0;
    sat_fs <= t_s15 ? sfs_s15 : 2'd0;
    sat_ft <= t_s15 ? sft_s15 : 2'd0;
    sat_fsum <= t_s15 ? sfsum_s15 + {2'b00, s_fty} + {2'b00, s_ftx} + {2'b00, s_fx} + {2'b00, s_fy} : 3'd0;
  end
endmodule

// Pipelined restoring divider: q = floor(num / den) (den > 0), BITS quotient bits per stage,
// ceil(NB / BITS) stages, sb_in carried alongside to sb_out.
module fu_divider #(
  parameter NB = 25, parameter DBW = 11, parameter BITS = 5, parameter SBW = 1
) (
  input  wire clk,
  input  wire [NB-1:0] num,
  input  wire [DBW-1:0] den,
  input  wire [SBW-1:0] sb_in,
  output wire [NB-1:0] q,
  output wire [SBW-1:0] sb_out
);
  localparam ST = (NB + BITS - 1) / BITS;
  // Stage k holds the partial remainder, the dividend bits still to bring down (shifted to the
  // top), the quotient so far, the divisor and the side band.
  reg [DBW:0] rem_r [0:ST-1];
  reg [NB-1:0] num_r [0:ST-1];
  reg [NB-1:0] q_r [0:ST-1];
  reg [DBW-1:0] den_r [0:ST-1];
  reg [SBW-1:0] sb_r [0:ST-1];
  genvar k;
  generate
    for (k = 0; k < ST; k = k + 1) begin : g_stage
      wire [DBW:0] rem_i = (k == 0) ? {(DBW + 1){1'b0}} : rem_r[k == 0 ? 0 : k - 1];
      wire [NB-1:0] num_i = (k == 0) ? num : num_r[k == 0 ? 0 : k - 1];
      wire [NB-1:0] q_i = (k == 0) ? {NB{1'b0}} : q_r[k == 0 ? 0 : k - 1];
      wire [DBW-1:0] den_i = (k == 0) ? den : den_r[k == 0 ? 0 : k - 1];
      wire [SBW-1:0] sb_i = (k == 0) ? sb_in : sb_r[k == 0 ? 0 : k - 1];
      localparam NBITS = (k == ST - 1) ? NB - BITS * (ST - 1) : BITS;
      reg [DBW:0] rem_o;
      reg [NB-1:0] num_o, q_o;
      reg [DBW+1:0] t, diff;
      integer b;
      always @* begin
        rem_o = rem_i;
        num_o = num_i;
        q_o = q_i;
        for (b = 0; b < NBITS; b = b + 1) begin
          t = {rem_o, num_o[NB-1]};  // bring down the next dividend bit
          num_o = num_o << 1;
          diff = t - {1'b0, den_i};  // one subtractor: its borrow is the comparison
          q_o = {q_o[NB-2:0], ~diff[DBW+1]};
          if (!diff[DBW+1]) t = diff;
          rem_o = t[DBW:0];  // t < 2 den: fits DBW + 1 bits
        end
      end
      always @(posedge clk) begin
        rem_r[k] <= rem_o;
        num_r[k] <= num_o;
        q_r[k] <= q_o;
        den_r[k] <= den_i;
        sb_r[k] <= sb_i;
      end
    end
  endgenerate
  assign q = q_r[ST-1];
  assign sb_out = sb_r[ST-1];
endmodule

// The unit normal's component from the divider's floor(2 |a| 2^NF / d): rounded to nearest,
// ties away from zero (fx::Round::rnd_inf), saturated symmetrically to W bits, then signed.
module fu_normal #(parameter NB = 25, parameter W = 16) (
  input  wire [NB-1:0] q2,
  input  wire neg,
  output wire signed [W-1:0] n,
  output wire sat
);
  wire [NB:0] mag = ({1'b0, q2} + 1'b1) >> 1;
  localparam [NB:0] HI = (1 << (W - 1)) - 1;
  assign sat = mag > HI;
  wire [W-1:0] m = sat ? HI[W-1:0] : mag[W-1:0];
  assign n = neg ? -$signed(m) : $signed(m);
endmodule
