from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.by_player_id import ByPlayerId
from ...models.by_player_name import ByPlayerName
from ...models.by_session import BySession
from ...models.error_out import ErrorOut
from ...models.withdrawal_out import WithdrawalOut
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    *,
    body: ByPlayerId | ByPlayerName | BySession,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(x_demoshape_actor, Unset):
        headers["x-demoshape-actor"] = x_demoshape_actor



    

    

    _kwargs: dict[str, Any] = {
        "method": "post",
        "url": "/api/withdrawals",
    }

    
    if isinstance(body, ByPlayerId):
        _kwargs["json"] = body.to_dict()
    elif isinstance(body, ByPlayerName):
        _kwargs["json"] = body.to_dict()
    else:
        _kwargs["json"] = body.to_dict()


    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorOut | WithdrawalOut | None:
    if response.status_code == 200:
        response_200 = WithdrawalOut.from_dict(response.json())



        return response_200

    if response.status_code == 400:
        response_400 = ErrorOut.from_dict(response.json())



        return response_400

    if response.status_code == 401:
        response_401 = ErrorOut.from_dict(response.json())



        return response_401

    if response.status_code == 403:
        response_403 = ErrorOut.from_dict(response.json())



        return response_403

    if response.status_code == 422:
        response_422 = ErrorOut.from_dict(response.json())



        return response_422

    if response.status_code == 500:
        response_500 = ErrorOut.from_dict(response.json())



        return response_500

    if response.status_code == 503:
        response_503 = ErrorOut.from_dict(response.json())



        return response_503

    if client.raise_on_unexpected_status:
        raise errors.UnexpectedStatus(response.status_code, response.content)
    else:
        return None


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorOut | WithdrawalOut]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    *,
    client: AuthenticatedClient,
    body: ByPlayerId | ByPlayerName | BySession,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> Response[ErrorOut | WithdrawalOut]:
    """ Delete one person's data everywhere; mark what was built on it (idempotent)

    Args:
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (ByPlayerId | ByPlayerName | BySession):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | WithdrawalOut]
     """


    kwargs = _get_kwargs(
        body=body,
x_demoshape_actor=x_demoshape_actor,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    *,
    client: AuthenticatedClient,
    body: ByPlayerId | ByPlayerName | BySession,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> ErrorOut | WithdrawalOut | None:
    """ Delete one person's data everywhere; mark what was built on it (idempotent)

    Args:
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (ByPlayerId | ByPlayerName | BySession):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | WithdrawalOut
     """


    return sync_detailed(
        client=client,
body=body,
x_demoshape_actor=x_demoshape_actor,

    ).parsed

async def asyncio_detailed(
    *,
    client: AuthenticatedClient,
    body: ByPlayerId | ByPlayerName | BySession,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> Response[ErrorOut | WithdrawalOut]:
    """ Delete one person's data everywhere; mark what was built on it (idempotent)

    Args:
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (ByPlayerId | ByPlayerName | BySession):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | WithdrawalOut]
     """


    kwargs = _get_kwargs(
        body=body,
x_demoshape_actor=x_demoshape_actor,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    *,
    client: AuthenticatedClient,
    body: ByPlayerId | ByPlayerName | BySession,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> ErrorOut | WithdrawalOut | None:
    """ Delete one person's data everywhere; mark what was built on it (idempotent)

    Args:
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (ByPlayerId | ByPlayerName | BySession):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | WithdrawalOut
     """


    return (await asyncio_detailed(
        client=client,
body=body,
x_demoshape_actor=x_demoshape_actor,

    )).parsed
