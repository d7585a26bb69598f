// Arithmetic primitives of the datapath units, the hardware of sc_models/datapath/fixed.hpp:
// re-quantisation with the five rounding modes (fx::requantise), symmetric saturation with its
// flag (fx::saturate, fx::quantise) and the constant-coefficient multiplier (fx::Kcm::apply).
// Combinational; the units place the pipeline registers. Verilog-2005.

// Rounding modes, numbered as fx::Round (sc_models/datapath/fixed.hpp).
`ifndef DP_LIB_V
`define DP_LIB_V
`define DP_TRN      0
`define DP_TRN_ZERO 1
`define DP_RND      2
`define DP_RND_INF  3
`define DP_RND_CONV 4

// floor(v / 2^SHIFT) rounded per MODE (SHIFT >= 1), as fx::requantise; or v * 2^-SHIFT
// (SHIFT <= 0). The result is OW bits wide, exact (OW = IW + 1 - SHIFT suffices for SHIFT >= 1,
// IW - SHIFT for SHIFT <= 0); no saturation here.
module dp_requant #(
  parameter IW = 32, parameter SHIFT = 1, parameter MODE = `DP_RND_INF,
  parameter OW = (SHIFT > 0) ? IW + 1 - SHIFT : IW - SHIFT
) (
  input  wire signed [IW-1:0] v,
  output wire signed [OW-1:0] q
);
  generate
    if (SHIFT <= 0) begin : g_left
      wire signed [IW-SHIFT-1:0] e = $signed(v) <<< (-SHIFT);
      assign q = e;
    end else begin : g_right
      // Floor quotient and remainder: an arithmetic shift and the low bits.
      wire signed [IW-SHIFT-1:0] fl = v[IW-1:SHIFT];
      wire [SHIFT-1:0] rem = v[SHIFT-1:0];
      wire neg = v[IW-1];
      wire rem_nz = |rem;
      wire half_bit = rem[SHIFT-1];
      wire below_half_nz;  // the bits below the half bit are not all zero
      if (SHIFT > 1) begin : g_low
        assign below_half_nz = |rem[SHIFT-2:0];
      end else begin : g_nolow
        assign below_half_nz = 1'b0;
      end
      wire gt_half = half_bit & below_half_nz;
      wire eq_half = half_bit & ~below_half_nz;
      wire ge_half = half_bit;
      reg up;
      always @* begin
        case (MODE)
          `DP_TRN:      up = 1'b0;
          `DP_TRN_ZERO: up = neg & rem_nz;
          `DP_RND:      up = ge_half;
          `DP_RND_INF:  up = gt_half | (eq_half & ~neg);
          default:      up = gt_half | (eq_half & fl[0]);
        endcase
      end
      wire signed [IW-SHIFT:0] s = $signed({fl[IW-SHIFT-1], fl}) + $signed({{(IW-SHIFT){1'b0}}, up});
      assign q = s;
    end
  endgenerate
endmodule

// Symmetric saturation of v into OW bits: [-(2^(OW-1)-1), 2^(OW-1)-1], flag when it clips
// (fx::saturate). IW >= OW.
module dp_sat #(parameter IW = 17, parameter OW = 16) (
  input  wire signed [IW-1:0] v,
  output wire signed [OW-1:0] q,
  output wire sat
);
  localparam signed [IW-1:0] HI = (64'sd1 <<< (OW - 1)) - 64'sd1;
  localparam signed [IW-1:0] LO = -HI;
  wire over = v > HI;
  wire under = v < LO;
  assign sat = over | under;
  assign q = over ? HI[OW-1:0] : (under ? LO[OW-1:0] : v[OW-1:0]);
endmodule

// fx::quantise: v with SHIFT more fraction bits than the OW-bit result, rounded per MODE, then
// saturated symmetrically (flag in sat).
module dp_quant #(
  parameter IW = 32, parameter SHIFT = 1, parameter MODE = `DP_RND_INF, parameter OW = 16
) (
  input  wire signed [IW-1:0] v,
  output wire signed [OW-1:0] q,
  output wire sat
);
  localparam EW = (SHIFT > 0) ? IW + 1 - SHIFT : IW - SHIFT;
  wire signed [EW-1:0] e;
  dp_requant #(.IW(IW), .SHIFT(SHIFT), .MODE(MODE), .OW(EW)) u_rq (.v(v), .q(e));
  generate
    if (EW > OW) begin : g_sat
      dp_sat #(.IW(EW), .OW(OW)) u_sat (.v(e), .q(q), .sat(sat));
    end else begin : g_fit
      // Narrower than the result: sign-extend; only -2^(OW-1) can clip then.
      wire signed [OW-1:0] x = e;
      wire clip = (x == {1'b1, {(OW-1){1'b0}}});
      assign q = clip ? {1'b1, {(OW-2){1'b0}}, 1'b1} : x;
      assign sat = clip;
    end
  endgenerate
endmodule

// Signed array multiplier, p = a * b: one (AW+1)-bit carry-chain adder per bit of b (the last,
// b's sign bit, subtracting), the low bit of each partial sum a bit of the product; on a
// Virtex-E each adder bit is one LUT (the AND of the partial product and the sum) on the carry
// chain: AW x BW LUTs. The partial sums are kept (keep) so that synthesis maps each row onto
// a carry chain instead of merging the rows into generic logic. With a constant b the rows of its
// zero bits vanish: a KCM of popcount(b) adders.
module dp_arraymul #(parameter AW = 16, parameter BW = 16) (
  input  wire signed [AW-1:0] a,
  input  wire signed [BW-1:0] b,
  output wire signed [AW+BW-1:0] p
);
  genvar j;
  generate
    for (j = 0; j < BW; j = j + 1) begin : g
      (* keep *) wire signed [AW:0] s;  // the partial sum after row j, divided by 2^j
      wire signed [AW:0] row = b[j] ? {a[AW-1], a} : {(AW + 1){1'b0}};
      if (j == 0) begin : g_first
        assign s = row;
      end else begin : g_next
        wire signed [AW:0] prev = {g[j-1].s[AW], g[j-1].s[AW:1]};  // its low bit is p[j-1]
        if (j == BW - 1) begin : g_sign
          assign s = prev - row;
        end else begin : g_row
          assign s = prev + row;
        end
      end
      if (j < BW - 1) begin : g_bit
        assign p[j] = s[0];
      end
    end
  endgenerate
  assign p[AW+BW-1:BW-1] = g[BW-1].s;
endmodule

// Constant-coefficient multiplier (fx::Kcm::apply): v (VF fraction bits) times RAW / 2^KF,
// rounded per MODE to OF fraction bits, saturated to OW bits. RAW is a synthesis-time
// constant, so the product is shifts and adds of v (dp_arraymul with a constant b).
module dp_kcm #(
  parameter IW = 16, parameter VF = 18, parameter RAWW = 16, parameter signed [RAWW-1:0] RAW = 0,
  parameter KF = 0, parameter OF = 18, parameter OW = 16, parameter MODE = `DP_RND_INF
) (
  input  wire signed [IW-1:0] v,
  output wire signed [OW-1:0] q,
  output wire sat
);
  localparam PW = IW + RAWW;
  wire signed [PW-1:0] p;
  dp_arraymul #(.AW(IW), .BW(RAWW)) u_m (.a(v), .b(RAW), .p(p));
  dp_quant #(.IW(PW), .SHIFT(VF + KF - OF), .MODE(MODE), .OW(OW)) u_q (.v(p), .q(q), .sat(sat));
endmodule

// Signed multiplier (dp_arraymul) and fx::mul's quantisation: a (AF fraction bits) times b (BF), to OW bits
// with OF fraction bits.
module dp_mul #(
  parameter AW = 16, parameter BW = 16, parameter AF = 18, parameter BF = 14,
  parameter OF = 18, parameter OW = 16, parameter MODE = `DP_RND_INF
) (
  input  wire signed [AW-1:0] a,
  input  wire signed [BW-1:0] b,
  output wire signed [OW-1:0] q,
  output wire sat
);
  wire signed [AW+BW-1:0] p;
  dp_arraymul #(.AW(AW), .BW(BW)) u_m (.a(a), .b(b), .p(p));
  dp_quant #(.IW(AW + BW), .SHIFT(AF + BF - OF), .MODE(MODE), .OW(OW)) u_q (.v(p), .q(q), .sat(sat));
endmodule
`endif
