from http import HTTPStatus
from typing import Any, cast
from urllib.parse import quote

import httpx

from ...client import AuthenticatedClient, Client
from ...types import Response, UNSET
from ... import errors

from ...models.error_out import ErrorOut
from ...models.label_in import LabelIn
from ...models.label_out import LabelOut
from ...types import UNSET, Unset
from typing import cast



def _get_kwargs(
    episode_id: str,
    *,
    body: LabelIn,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> dict[str, Any]:
    headers: dict[str, Any] = {}
    if not isinstance(x_demoshape_actor, Unset):
        headers["x-demoshape-actor"] = x_demoshape_actor



    

    

    _kwargs: dict[str, Any] = {
        "method": "put",
        "url": "/api/episodes/{episode_id}/label".format(episode_id=quote(str(episode_id), safe=""),),
    }

    _kwargs["json"] = body.to_dict()

    headers["Content-Type"] = "application/json"

    _kwargs["headers"] = headers
    return _kwargs



def _parse_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> ErrorOut | LabelOut | None:
    if response.status_code == 200:
        response_200 = LabelOut.from_dict(response.json())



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

    if response.status_code == 404:
        response_404 = ErrorOut.from_dict(response.json())



        return response_404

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


def _build_response(*, client: AuthenticatedClient | Client, response: httpx.Response) -> Response[ErrorOut | LabelOut]:
    return Response(
        status_code=HTTPStatus(response.status_code),
        content=response.content,
        headers=response.headers,
        parsed=_parse_response(client=client, response=response),
    )


def sync_detailed(
    episode_id: str,
    *,
    client: AuthenticatedClient,
    body: LabelIn,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> Response[ErrorOut | LabelOut]:
    """ Label one episode (exclude / include, quality, reason); audited

    Args:
        episode_id (str): <game_id>:<index>
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (LabelIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | LabelOut]
     """


    kwargs = _get_kwargs(
        episode_id=episode_id,
body=body,
x_demoshape_actor=x_demoshape_actor,

    )

    response = client.get_httpx_client().request(
        **kwargs,
    )

    return _build_response(client=client, response=response)

def sync(
    episode_id: str,
    *,
    client: AuthenticatedClient,
    body: LabelIn,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> ErrorOut | LabelOut | None:
    """ Label one episode (exclude / include, quality, reason); audited

    Args:
        episode_id (str): <game_id>:<index>
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (LabelIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | LabelOut
     """


    return sync_detailed(
        episode_id=episode_id,
client=client,
body=body,
x_demoshape_actor=x_demoshape_actor,

    ).parsed

async def asyncio_detailed(
    episode_id: str,
    *,
    client: AuthenticatedClient,
    body: LabelIn,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> Response[ErrorOut | LabelOut]:
    """ Label one episode (exclude / include, quality, reason); audited

    Args:
        episode_id (str): <game_id>:<index>
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (LabelIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        Response[ErrorOut | LabelOut]
     """


    kwargs = _get_kwargs(
        episode_id=episode_id,
body=body,
x_demoshape_actor=x_demoshape_actor,

    )

    response = await client.get_async_httpx_client().request(
        **kwargs
    )

    return _build_response(client=client, response=response)

async def asyncio(
    episode_id: str,
    *,
    client: AuthenticatedClient,
    body: LabelIn,
    x_demoshape_actor: None | str | Unset = UNSET,

) -> ErrorOut | LabelOut | None:
    """ Label one episode (exclude / include, quality, reason); audited

    Args:
        episode_id (str): <game_id>:<index>
        x_demoshape_actor (None | str | Unset): who is acting, for the audit log
        body (LabelIn):

    Raises:
        errors.UnexpectedStatus: If the server returns an undocumented status code and Client.raise_on_unexpected_status is True.
        httpx.TimeoutException: If the request takes longer than Client.timeout.

    Returns:
        ErrorOut | LabelOut
     """


    return (await asyncio_detailed(
        episode_id=episode_id,
client=client,
body=body,
x_demoshape_actor=x_demoshape_actor,

    )).parsed
