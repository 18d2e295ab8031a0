import torch

from dfx.models.dit import DualBranchDiT, FlowMatchingDiT
from dfx.models.observation import StateInstructionEncoder

ARCH = dict(dim=32, depth=4, heads=4, context_dim=16, horizon=3, action_dim=2)


def context(b=2, n=5, depth=4, seed=0):
    from dfx.models.context import LayerwiseContext

    g = torch.Generator().manual_seed(seed)
    return LayerwiseContext(
        [torch.randn(b, n, 16, generator=g) for _ in range(depth)], torch.ones(b, n, dtype=torch.bool)
    )


def count(modules):
    return sum(p.numel() for m in modules for p in m.parameters())


def test_shared_blocks_are_one_set_of_parameters_in_both_paths():
    model = DualBranchDiT(**ARCH, shared_layers=2)
    for i in range(2):
        assert model.discrete_path[i] is model.continuous_path[i]
    for i in range(2, 4):
        assert model.discrete_path[i] is not model.continuous_path[i]
    # both paths' losses reach the same shared tensors
    ctx = context()
    logits, vel = model(
        ctx, z=torch.zeros(2, 6, dtype=torch.long), rho=torch.ones(2), x=torch.randn(2, 3, 2), gamma=torch.ones(2)
    )
    w = model.shared[1].ff[0].weight
    g_disc = torch.autograd.grad(logits.sum(), w, retain_graph=True)[0]
    g_cont = torch.autograd.grad(vel.sum(), w)[0]
    assert g_disc.abs().sum() > 0 and g_cont.abs().sum() > 0


def test_unique_layer_count():
    from dfx.models.blocks import DiTBlock

    for ls in range(0, 5):
        model = DualBranchDiT(**ARCH, shared_layers=ls)
        blocks = [m for m in model.modules() if isinstance(m, DiTBlock)]
        assert len(blocks) == ls + 2 * (4 - ls)


def test_each_path_has_the_baselines_parameters():
    base = FlowMatchingDiT(**ARCH)
    for ls in (0, 1, 4):
        model = DualBranchDiT(**ARCH, shared_layers=ls)
        g = model.parameter_groups()
        cont_path = count(g["shared"] + g["continuous_branch"] + g["continuous_io"])
        disc_blocks = count(g["shared"] + g["discrete_branch"])
        assert cont_path == count([base])
        assert disc_blocks == count(base.parameter_groups()["blocks"])


def test_interleave_alternates_cross_and_self():
    model = DualBranchDiT(**ARCH, shared_layers=1)
    assert [b.cross for b in model.continuous_path] == [True, False, True, False]
    flat = DualBranchDiT(**ARCH, shared_layers=1, interleave=False)
    assert all(b.cross for b in flat.continuous_path)


def test_isolation_without_and_with_branch_communication():
    ctx = context()
    x, gamma = torch.randn(2, 3, 2), torch.ones(2)
    z1, z2 = torch.zeros(2, 6, dtype=torch.long), torch.full((2, 6), 200)
    rho = torch.zeros(2)
    for comm, differs in ((False, False), (True, True)):
        torch.manual_seed(0)
        model = DualBranchDiT(**ARCH, shared_layers=1, branch_comm=comm)
        _, v1 = model(ctx, z=z1, rho=rho, x=x, gamma=gamma)
        _, v2 = model(ctx, z=z2, rho=rho, x=x, gamma=gamma)
        assert (not torch.allclose(v1, v2)) == differs


def test_context_mask_hides_padded_tokens():
    model = FlowMatchingDiT(**ARCH)
    ctx = context(b=1, n=5)
    ctx.mask[:, 3:] = False
    x, tau = torch.randn(1, 3, 2), torch.ones(1)
    before = model(ctx, x, tau)
    for layer in ctx.layers:
        layer[:, 3:] = 100.0
    assert torch.allclose(before, model(ctx, x, tau), atol=1e-6)


def test_precomputed_context_gives_the_same_output():
    torch.manual_seed(0)
    model = DualBranchDiT(**ARCH, shared_layers=1)
    ctx = context()
    x, g = torch.randn(2, 3, 2), torch.rand(2)
    _, v = model(ctx, x=x, gamma=g)
    _, v_cached = model(ctx, x=x, gamma=g, kv_cache=model.precompute_context(ctx))
    assert torch.allclose(v, v_cached, atol=1e-6)


def test_encoder_gives_one_context_per_dit_layer_and_reads_the_instruction():
    torch.manual_seed(0)
    enc = StateInstructionEncoder(state_dim=5, dim=16, layers=2, heads=2, dit_depth=4)
    state = torch.randn(2, 5)
    ctx = enc(state, ["reach the goal", "open the drawer now"])
    assert len(ctx.layers) == 4 and ctx.layers[0].shape[0] == 2 and ctx.layers[0].shape[2] == 16
    assert ctx.mask.shape == ctx.layers[0].shape[:2]
    assert ctx.mask[0].sum() < ctx.mask[1].sum()  # shorter instruction, fewer valid tokens
    other = enc(state, ["push the puck", "open the drawer now"])
    assert not torch.allclose(ctx.layers[-1][0], other.layers[-1][0])
    assert torch.allclose(ctx.layers[-1][1], other.layers[-1][1], atol=1e-5)
