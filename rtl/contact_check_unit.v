// Contact check unit (paper section 4.3.2, Fig. 4; the model: hw::bbox_candidate and
// hw::contact_sector in sc_models/datapath/units.hpp).
//
// One pair (particle i, its neighbour j) per clock. dx = (bnd_j + xj) - (bnd_i + xi) from the
// column-relative x words and the two columns' boundary registers (two adders, one subtractor),
// dy = yj - yi (the second subtractor); candidate = |dx| < 2R and |dy| < 2R (four comparators,
// 2R = 2^PF position LSB). For a candidate the unit also gives the direction sector of j seen
// from i (six 60-degree sectors centred on 0, 60, ..., 300 degrees; the boundary at 30 degrees
// is 443 |dy| = 256 |dx|, 443/256 standing for sqrt(3), a constant-coefficient multiplier) and
// the L1 distance |dx| + |dy| that slot assignment compares. sector and l1 are defined only when
// candidate is 1 (|dx|, |dy| < 2^PF: l1 < 2^(PF+1), PF + 1 bits); they are 0 otherwise.
//
// Latency 3 clocks (input sampled at edge 1, outputs registered at edge 3), initiation
// interval 1 pair per clock. Stage 1: the two global x and dy. Stage 2: dx and the four
// comparisons. Stage 3: the sector's comparison and the L1 adder.
//
// W: the position word; PF: position fraction bits (2R = 2^PF); XW: the boundary registers.
`include "dp_lib.v"
module contact_check_unit #(
  parameter W = 16, parameter PF = 10, parameter XW = 32
) (
  input  wire clk,
  input  wire in_valid,
  input  wire signed [XW-1:0] bnd_i,
  input  wire signed [XW-1:0] bnd_j,
  input  wire signed [W-1:0] xi,
  input  wire signed [W-1:0] yi,
  input  wire signed [W-1:0] xj,
  input  wire signed [W-1:0] yj,
  output reg  out_valid,
  output reg  candidate,
  output reg  [2:0] sector,
  output reg  [PF:0] l1
);
  localparam GW = XW + 1;  // a global x: boundary plus column-relative x
  localparam DW = XW + 2;  // dx
  localparam signed [DW-1:0] D = 1 <<< PF;

  // Stage 1.
  reg v_s1 = 1'b0;
  reg signed [GW-1:0] gi_s1, gj_s1;
  reg signed [W:0] dy_s1;
  always @(posedge clk) begin
    v_s1 <= in_valid;
    gi_s1 <= $signed(bnd_i) + $signed(xi);
    gj_s1 <= $signed(bnd_j) + $signed(xj);
    dy_s1 <= $signed(yj) - $signed(yi);
  end

  // Stage 2.
  wire signed [DW-1:0] dx = $signed(gj_s1) - $signed(gi_s1);
  wire signed [DW-1:0] dy = $signed(dy_s1);
  wire in_x = (dx > -D) && (dx < D);
  wire in_y = (dy > -D) && (dy < D);
  // A candidate's |dx|, |dy| < 2^PF: only their low PF bits go on.
  /* verilator lint_off UNUSEDSIGNAL */
  wire [DW-1:0] adx = dx[DW-1] ? -dx : dx;
  wire [DW-1:0] ady = dy[DW-1] ? -dy : dy;
  /* verilator lint_on UNUSEDSIGNAL */
  reg v_s2 = 1'b0;
  reg c_s2, dx_pos_s2, dx_neg_s2, dy_pos_s2;
  reg [PF-1:0] ax_s2, ay_s2;
  always @(posedge clk) begin
    v_s2 <= v_s1;
    c_s2 <= in_x & in_y;
    dx_pos_s2 <= !dx[DW-1] && dx != 0;
    dx_neg_s2 <= dx[DW-1];
    dy_pos_s2 <= !dy[DW-1] && dy != 0;
    ax_s2 <= adx[PF-1:0];
    ay_s2 <= ady[PF-1:0];
  end

  // Stage 3.
  wire [PF+9:0] ay443 = ay_s2 * 10'd443;  // the KCM: 443 = 256 + 128 + 32 + 16 + 8 + 2 + 1
  wire [PF+9:0] ax256 = {2'b00, ax_s2, 8'd0};
  wire flat = ay443 < ax256;  // within 30 degrees of the x axis
  reg [2:0] sec;
  always @* begin
    if (flat) sec = dx_pos_s2 ? 3'd0 : 3'd3;
    else if (dy_pos_s2) sec = !dx_neg_s2 ? 3'd1 : 3'd2;
    else sec = !dx_pos_s2 ? 3'd4 : 3'd5;
  end
  always @(posedge clk) begin
    out_valid <= v_s2;
    candidate <= c_s2;
    sector <= c_s2 ? sec : 3'd0;
    l1 <= c_s2 ? {1'b0, ax_s2} + {1'b0, ay_s2} : {(PF+1){1'b0}};
  end
endmodule
